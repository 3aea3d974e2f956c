#include "Backend.H"

#include "error/error.H"

namespace sphFoam
{
void Backend::upload(const ParticleSet&)
{
    throw FatalError("the " + name() + " back end cannot take a fluid state from the host (upload): "
                     "parallel runs need the cpu back end");
}
} // namespace sphFoam
