// Still water in a tank: the interior pressure against p = rho0 g (H - z).
// Each particle's pressure and position are averaged over the snapshots
// (matched by id: the residual sloshing of a tank, whose phase at one instant
// depends on round-off, averages out; a wrong pressure does not), and the RMS
// of p - rho0 g (H - z) over the particles at least `margin` from the walls,
// the bed and the surface is reported as a fraction of rho0 g H. H is the top
// particle's height in the last snapshot plus dx/2 (the free surface lies half
// a layer above the top layer's centres). The walls are the boundary
// particles' bounding box; a fluid particle outside it has leaked.
// Used by `postProcess -func hydrostaticPressure`, the tank test and the benchmarks.
#pragma once

#include "ParticleSet.H"

#include <cstddef>
#include <vector>

namespace sphFoam
{
namespace validation
{
struct HydrostaticInputs
{
    double rho0 = 1000;
    double g = 9.81;       //!< |g|, pointing down z
    double dx = 0;
    double margin = 0;     //!< distance from walls, bed and surface of the compared particles
    int dimension = 2;
};

struct HydrostaticResult
{
    double H = 0;               //!< free surface height above the bed
    double rmsError = 0;        //!< RMS of p - rho0 g (H - z), as a fraction of rho0 g H
    std::size_t compared = 0;   //!< particles in the interior, present in every snapshot
    std::size_t outside = 0;    //!< particle-snapshots outside the walls' bounding box
    int snapshots = 0;
};

//- snapshots: the fluid at the averaged times (the last one gives H); boundary:
//  the walls. FatalError when no snapshot is given or no particle is interior.
HydrostaticResult analyseHydrostatic(const std::vector<ParticleSet>& snapshots, const ParticleSet& boundary,
                                     const HydrostaticInputs& in);
} // namespace validation
} // namespace sphFoam
