#include "Backend.H"

#include "error/error.H"

namespace sphFoam
{
void Backend::upload(const ParticleSet&)
{
    throw FatalError("the " + name() + " back end cannot take a fluid state from the host (upload): "
                     "a parallel run refreshes its ghosts this way (the cpu and cuda back ends offer it)");
}
} // namespace sphFoam
