// A block of fluid particles for blockParticles: a box filled on a lattice of
// spacing dx (particle centres at (i + 1/2) dx from the lower corner), with an
// initial velocity and a hydrostatic density below a free-surface level:
//   p = rho0 (-g_z) (zs - z),  rho = rho0 (1 + p/B)^(1/gamma)   (Tait, Eq. 5)
// A channel block may start from the design's log-law profile instead of a
// uniform velocity, so that a run starts near equilibrium:
//   velocityProfile { type logLaw; a $a; b $b; ks $ks; bed 0; }
// jitter f (0 <= f < 0.5, default 0) moves each particle by a uniform random
// offset in [-f dx, f dx] along each axis (a fixed seed per block: the same
// case gives the same particles): a start off the lattice, for stress tests.
#pragma once

#include "ParticleSet.H"
#include "case/LogLawProfile.H"
#include "primitives/Vec3.H"

#include <functional>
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
    //- Optional initial log-law profile along x over the bed z = bed (Eq. 19):
    //  u(z) = max(0, a ln((z - bed)/ks) + b), replacing velocity.x.
    bool logLaw = false;
    LogLawProfile profile;              //!< u(z) when logLaw
    double jitter = 0;                  //!< random offset, fraction of dx per axis
    const Dictionary* dict = nullptr;   //!< where it was defined (for messages)
    //- The keywords that place its lower and upper bounds, for messages.
    std::string minKeyword = "min", maxKeyword = "max";
    //- A block that fills itself (a channel's water, ChannelBlock.H): min and
    //  max are then its extent, and fill() calls this.
    std::function<void(ParticleSet&, const SceneParameters&)> selfFill;

    //- Read `name { type box; min (..); max (..); velocity (..); freeSurface z; }`.
    static FluidBlock read(const std::string& name, const Dictionary& d, int dimension);

    //- Do the interiors of two blocks intersect?
    bool overlaps(const FluidBlock& o, int dimension) const;

    //- Append the block's particles to fluid (ids continue from fluid.size()).
    void fill(ParticleSet& fluid, const SceneParameters& scene) const;
};

//- Append one fluid particle at x with velocity U, at rest in the hydrostatic
//  pressure below the free surface z = surface (zero above), its density from
//  Tait's equation: the start of every fluid block.
void appendHydrostatic(ParticleSet& fluid, const dvec& x, const rvec& U, double surface, double mass,
                       const SceneParameters& scene);
} // namespace sphFoam
