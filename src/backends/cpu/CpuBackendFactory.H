// Picks the precompiled CpuBackend instantiation for a scene.
//
// Instantiated (CpuBackend2D.C, CpuBackend3D.C): dimension {2, 3} x kernel
// {gaussian, wendlandC2, cubicSpline} x density diffusion {none,
// molteniColagrossi, fourtakas} x friction {none, boundaryFrictionForce},
// viscosity artificial: 36 instantiations.
// Periodic axes are not a template parameter: the periodic shift is fixed per
// visited cell range (CellList), so nothing per pair depends on it.
#pragma once

#include <memory>

namespace sphFoam
{
class Backend;
class ParticleSet;
struct SceneParameters;

std::unique_ptr<Backend> makeCpuBackend(const SceneParameters& scene, const ParticleSet& fluid,
                                        const ParticleSet& boundary);

namespace detail
{
std::unique_ptr<Backend> makeCpuBackend2D(const SceneParameters&, const ParticleSet&, const ParticleSet&);
std::unique_ptr<Backend> makeCpuBackend3D(const SceneParameters&, const ParticleSet&, const ParticleSet&);
}
} // namespace sphFoam
