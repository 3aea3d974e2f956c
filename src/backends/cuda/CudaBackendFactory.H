// The CUDA back end, seen from plain C++ (no CUDA headers): the factory, the
// device query and the list of compiled instantiations. Built only when CMake
// finds a CUDA compiler (SPHFOAM_HAVE_CUDA); the selector
// (src/backends/selector/BackendSelection.C) calls it.
//
// Instantiated on the GPU (CudaBackend<Dim>D<Kernel>.cu): dimension {2, 3} x
// the combinations of cudaOptions::Compiled (backends/common/CompiledOptions.H):
// kernel {gaussian, wendlandC2} x viscosity artificial x density diffusion
// {none, fourtakas} x friction {none, boundaryFrictionForce}, and kernel
// wendlandC4 x viscosity {artificial, laminar} x density diffusion {none,
// fourtakas} without friction: 24. A scene asking for another combination gets
// FatalError naming these (cudaSupports(), from the same list).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace sphFoam
{
class Backend;
class ParticleSet;
struct SceneParameters;

//- Number of CUDA devices (0 when none, or the driver is missing).
int cudaDeviceCount();

//- Make device index % cudaDeviceCount() the current one (a parallel run: one GPU a rank).
void useCudaDevice(int index);

//- Name of device 0 ("NVIDIA H100 80GB HBM3"), "" when none.
std::string cudaDeviceName();

//- Device memory in use on device 0 (total - free, bytes): for memory reports.
std::size_t cudaDeviceMemoryUsed();

//- True when an instantiation for the scene's options is compiled; otherwise
//  why (names the compiled options) in *why.
bool cudaSupports(const SceneParameters& scene, std::string* why = nullptr);

//- What the GPU compiles, in words ("dimension 2, 3 x kernel gaussian, ...; ..."),
//  from cudaOptions::Compiled.
std::string cudaCompiledOptions();

//- The CUDA back end for a scene. Throws FatalError when the scene needs an
//  instantiation that is not compiled, or when no device is there.
std::unique_ptr<Backend> makeCudaBackend(const SceneParameters& scene, const ParticleSet& fluid,
                                         const ParticleSet& boundary);

namespace detail
{
//- The instantiations of one dimension and kernel option (CudaInstantiations.cuh,
//  one .cu file each); nullptr when the scene's other options are not compiled.
template<int Dim, class KernelOpt>
std::unique_ptr<Backend> makeCudaBackendFor(const SceneParameters&, const ParticleSet&, const ParticleSet&);
}
} // namespace sphFoam
