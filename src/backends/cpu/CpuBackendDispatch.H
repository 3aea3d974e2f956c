// Dispatch from the scene's names to one CpuBackend instantiation of a dimension.
// Included by CpuBackend2D.C and CpuBackend3D.C only.
#pragma once

#include "CpuBackend.H"
#include "CpuBackendFactory.H"

#include "sph/densityDiffusion/DensityDiffusion.H"
#include "sph/kernels/CubicSpline.H"
#include "sph/kernels/Gaussian.H"
#include "sph/kernels/WendlandC2.H"

#include <memory>

namespace sphFoam
{
namespace detail
{
template<int Dim, class Kernel, class Diffusion>
std::unique_ptr<Backend> makeWith(const SceneParameters& s, const Diffusion& diffusion,
                                  const ParticleSet& fluid, const ParticleSet& boundary)
{
    using B = CpuBackend<Dim, Kernel, Diffusion, NoFriction>;
    typename B::Pair pair{Kernel(s.h()), MonaghanArtificialViscosity(s.alpha, s.beta, s.h()), diffusion};
    return std::make_unique<B>(s, pair, fluid, boundary);
}

template<int Dim, class Kernel>
std::unique_ptr<Backend> makeWithKernel(const SceneParameters& s, const ParticleSet& fluid, const ParticleSet& boundary)
{
    if (s.densityDiffusion == "molteniColagrossi")
        return makeWith<Dim, Kernel>(s, DensityDiffusionMolteniColagrossi2009(s.delta, s.h(), s.cs), fluid, boundary);
    if (s.densityDiffusion == "fourtakas")
        return makeWith<Dim, Kernel>(s, DensityDiffusionFourtakas2019(s.delta, s.h(), s.cs, s.rho0, s.g), fluid, boundary);
    return makeWith<Dim, Kernel>(s, NoDensityDiffusion(), fluid, boundary);
}

template<int Dim>
std::unique_ptr<Backend> makeForDimension(const SceneParameters& s, const ParticleSet& fluid, const ParticleSet& boundary)
{
    if (s.kernel == "wendlandC2") return makeWithKernel<Dim, WendlandC2Kernel<Dim>>(s, fluid, boundary);
    if (s.kernel == "cubicSpline") return makeWithKernel<Dim, CubicSplineKernel<Dim>>(s, fluid, boundary);
    return makeWithKernel<Dim, GaussianKernel<Dim>>(s, fluid, boundary);
}
} // namespace detail
} // namespace sphFoam
