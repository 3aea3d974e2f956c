// The walls' per-patch tables of a scene, built once on the host for either
// back end: Lennard-Jones by patch (Eq. 6), the largest r0, the Boundary
// Friction Force's C_rough/dx and range by patch (Eq. 9). The evaluator that
// uses them is sph/boundary/WallInteraction.H.
#pragma once

#include "sph/boundary/LennardJonesMonaghan1994.H"
#include "sph/friction/Friction.H"

#include "case/SceneParameters.H"

#include "ParticleSet.H"
#include "error/error.H"

#include <algorithm>
#include <string>
#include <vector>

namespace sphFoam
{
struct WallTables
{
    std::vector<LennardJonesMonaghan1994> lj;   //!< by patch
    real ljRange2 = 0;                          //!< the largest r0^2
    BoundaryFrictionForce friction;             //!< all zero where no patch has friction

    //- The friction term of a back end's instantiation.
    template<class Friction>
    Friction frictionTerm() const
    {
        if constexpr (Friction::enabled) return friction;
        else return Friction();
    }

    //- The squared reach of the wall terms (Lennard-Jones, and the friction
    //  ranges where compiled in): how far a back end looks for boundary particles.
    template<class Friction>
    double reach2() const
    {
        double r2 = double(ljRange2);
        if constexpr (Friction::enabled)
            for (int p = 0; p < BoundaryFrictionForce::maxPatches; ++p) r2 = std::max(r2, double(friction.range2[p]));
        return r2;
    }
};

//- The tables of a scene; FatalError beyond 32 patches: a particle's friction
//  patches are the bits of one unsigned, and the CUDA back end packs the patch
//  in 5 bits.
inline WallTables makeWallTables(const SceneParameters& s)
{
    const std::size_t maxPatches = std::size_t(BoundaryFrictionForce::maxPatches);
    if (s.patches.size() > maxPatches)
        throw FatalError("at most " + std::to_string(maxPatches) + " boundary patches are supported (a particle's "
                         "friction patches are the bits of one word), the case has " + std::to_string(s.patches.size()));
    WallTables t;
    for (std::size_t p = 0; p < s.patches.size(); ++p)
    {
        const BoundaryPatch& patch = s.patches[p];
        t.lj.emplace_back(patch.d0, patch.r0, patch.p1, patch.p2);
        t.ljRange2 = std::max(t.ljRange2, real(patch.r0 * patch.r0));
        if (!patch.friction) continue;
        t.friction.CroughOverDx[p] = real(patch.Crough / s.dx);
        const double range = patch.frictionRange == "kernel" ? s.support() : patch.r0;
        t.friction.range2[p] = real(range * range);
    }
    return t;
}

//- Every boundary particle's patch is one of the scene's (the tables' index).
inline void checkBoundaryPatches(const ParticleSet& boundary, const SceneParameters& s)
{
    for (const int p : boundary.patch)
        if (p < 0 || std::size_t(p) >= s.patches.size())
            throw FatalError("boundary particle of patch " + std::to_string(p) + ": the case has "
                             + std::to_string(s.patches.size()) + " patches (constant/domain)");
}
} // namespace sphFoam
