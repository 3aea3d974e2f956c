// A block of fluid particles for blockParticles: a box filled on a lattice of
// spacing dx (particle centres at (i + 1/2) dx from the lower corner), with an
// initial velocity and a hydrostatic density below a free-surface level:
//   p = rho0 (-g_z) (zs - z),  rho = rho0 (1 + p/B)^(1/gamma)   (Tait, Eq. 5)
#pragma once

#include "ParticleSet.H"
#include "primitives/Vec3.H"

#include <string>

namespace sphFoam
{
class Dictionary;
struct SceneParameters;

struct FluidBlock
{
    std::string name;
    dvec min, max;
    dvec velocity;
    double freeSurface = 0;   //!< z of the free surface for the hydrostatic density
    const Dictionary* dict = nullptr;   //!< where it was defined (for messages)

    //- Read `name { type box; min (..); max (..); velocity (..); freeSurface z; }`.
    static FluidBlock read(const std::string& name, const Dictionary& d, int dimension);

    //- Do the interiors of two blocks intersect?
    bool overlaps(const FluidBlock& o, int dimension) const;

    //- Append the block's particles to fluid (ids continue from fluid.size()).
    void fill(ParticleSet& fluid, const SceneParameters& scene) const;
};
} // namespace sphFoam
