#include "CpuBackendFactory.H"

#include "solver/Backend.H"
#include "case/SceneParameters.H"

namespace sphFoam
{
std::unique_ptr<Backend> makeCpuBackend(const SceneParameters& scene, const ParticleSet& fluid,
                                        const ParticleSet& boundary)
{
    return scene.dimension == 2 ? detail::makeCpuBackend2D(scene, fluid, boundary)
                                : detail::makeCpuBackend3D(scene, fluid, boundary);
}
} // namespace sphFoam
