// The walls' friction force, per patch and along the wetted perimeter, from
// the solver's own Boundary Friction Force (doc/physics.md §3.2-3.3, Eq. 9)
// evaluated on the host on a particle state: the same WallInteraction::add
// (which friction patches a fluid particle touches: within the patch's range of
// one of its boundary particles, periodic images included) and the same
// BoundaryFrictionForce::acceleration, with the tables the back ends build
// (backends/common/WallTables.H: C_rough/dx and the range of each patch, from
// constant/boundaryProperties). Per patch p (fluid particles of the reach only;
// an inlet's buffer, imposed, feels none):
//   F_p    = sum_i m_i a_f,p(v_i) / L          the friction force on the fluid per unit length (N/m)
//   drag_p = -F_p . x                          the shear force the patch carries per unit length
//   a_f,p(v) = -(C_rough,p/dx)|v| v            (acceleration(v, bit p): a corner particle feels each patch once)
// and its distribution along the patch: the touching particles (of a patch
// that does not reach the section's axis, the fluid's volume-weighted mean y,
// those on each side of it apart: one patch may be both side walls) binned by
// dx along their direction in the y-z plane
// (the principal axis of their (y, z); bins centred on the particles' lines,
// their phase the circular mean of s/dx), tau(s) = -sum m a_f,x / (L dx) in each
// bin (N/m^2), so that the bins add up to drag_p. In 2-D a patch is one bin
// (per unit width).
#pragma once

#include "CellList.H"
#include "ParticleSet.H"
#include "backends/common/WallTables.H"
#include "case/SceneParameters.H"

#include <string>
#include <vector>

namespace sphFoam
{
struct ShearBin
{
    int side = 0;          //!< a patch off the axis: 0 y below it, 1 above; else 0
    double s = 0;          //!< bin centre along that side's direction (m; 2-D: 0)
    double y = 0, z = 0;   //!< mean position of the bin's touching particles (m)
    double tau = 0;        //!< -sum m a_f,x / (L ds): the wall shear stress (N/m^2; 2-D: per unit width, N/m)
    double particles = 0;  //!< touching particles (per snapshot)
};

struct PatchShear
{
    std::string name;
    int patch = 0;
    double Crough = 0;
    dvec force;            //!< sum m a_f / L on the fluid (N/m)
    double drag = 0;       //!< -force.x (N/m)
    double share = 0;      //!< drag / the friction patches' total drag
    double particles = 0;  //!< fluid particles touching it (per snapshot)
    double perimeter = 0;  //!< its wetted length: the span of its bins (2-D: 1, a unit width)
    std::vector<ShearBin> bins;
};

struct WallShearResult
{
    std::vector<PatchShear> patches;   //!< the friction patches, in patch order
    double drag = 0;                   //!< their total (N/m)
    double weight = 0;                 //!< sum m g_x / L: the weight along the flow per unit length (N/m)
    //- drag / weight: 1 in uniform flow when the friction carries all the
    //  shear (the Lennard-Jones walls add normal forces only, on average)
    double balance = 0;
    //- The share of the patch named `bed` (else the first friction patch).
    double bedShare = 0;
    int bedPatch = -1;                 //!< that patch (-1: none)
    double axis = 0;                   //!< the section's axis: the fluid's volume-weighted mean y (m)
};

class WallShear
{
public:
    //- The static boundary of the case (its patches as constant/domain numbers them).
    WallShear(const SceneParameters& scene, const ParticleSet& boundary);
    bool hasFriction() const { return !frictionPatches_.empty(); }
    //- The friction of the fluid particles of `fluid` (fluidPatch only) over a
    //  reach of `length`; snapshots: how many time folders `fluid` pools (with
    //  masses divided by it), for the particle counts.
    WallShearResult evaluate(const ParticleSet& fluid, double length, int snapshots = 1) const;

private:
    struct Touch
    {
        int patch, side;
        double y, z, fx;
    };
    std::vector<Touch> touches(const ParticleSet& fluid, WallShearResult& r, double length) const;
    void distribute(WallShearResult& r, const std::vector<Touch>& t, double length, int snapshots) const;
    //- One side of a patch (-1: the whole patch): its bins.
    void bin(PatchShear& ps, int side, const std::vector<Touch>& t, double length, int snapshots) const;

    SceneParameters scene_;
    WallTables tables_;
    std::vector<int> frictionPatches_;
    int bedPatch_ = -1;
    CellGrid grid_;
    CellList cells_;
    std::vector<dvec> bx_;
    std::vector<int> bpatch_;
};
} // namespace sphFoam
