// Run-time guards of sphFoam (controlDict `guards { ... }`, all optional):
//   densityBand       0.3    rho must stay within rho0 (1 +- band)
//   maxOutside        0.01   fraction of fluid particles allowed outside the domain
//                            (non-periodic axes; splashes may leave a little)
//   minDeltaTRatio    1e-4   the time step may not fall below this fraction of the first one
//   interval          100    steps between checks (and at every write)
// Every value is checked as finite first (NaN/Inf in positions, velocity, density).
// The checks compare with ranges written so that NaN fails them: they hold under
// fast-math-free builds and do not rely on std::isnan alone.
#pragma once

#include "ParticleSet.H"
#include "primitives/Vec3.H"

#include <string>

namespace sphFoam
{
class Dictionary;
class CellGrid;

//- What check() found: empty when the state is sound.
struct GuardReport
{
    std::string what;            //!< what is wrong, with particle ids and positions
    bool invalidState = false;   //!< a non-finite or out-of-band value (not only particles that left the domain)
    bool empty() const { return what.empty(); }
};

struct RunTimeGuards
{
    double densityBand = 0.3;
    double maxOutside = 0.01;
    double minDeltaTRatio = 1e-4;
    int interval = 100;

    static RunTimeGuards read(const Dictionary& controlDict);

    GuardReport check(const ParticleSet& fluid, double rho0, const dvec& lower, const dvec& upper,
                      const bool periodic[3], int dimension) const;
    std::string checkDeltaT(double deltaT, double firstDeltaT) const;
};
} // namespace sphFoam
