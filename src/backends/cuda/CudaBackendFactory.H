// The CUDA back end, seen from plain C++ (no CUDA headers): the factory, the
// device query and the list of compiled instantiations. Built only when CMake
// finds a CUDA compiler (SPHFOAM_HAVE_CUDA); the selector
// (applications/solvers/sphFoam/BackendSelection.C) calls it.
//
// Instantiated on the GPU (CudaBackend2D*.cu, CudaBackend3D*.cu): dimension
// {2, 3} x kernel {gaussian, wendlandC2} x density diffusion {none, fourtakas} x
// friction {none, boundaryFrictionForce}, viscosity artificial: 16. A scene
// asking for another combination gets FatalError naming these (cudaSupports()).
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
struct BoundaryFrictionForce;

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

//- The kernel / diffusion names compiled on the GPU (for messages).
const std::vector<std::string>& cudaCompiledKernels();
const std::vector<std::string>& cudaCompiledDiffusions();

//- The CUDA back end for a scene. Throws FatalError when the scene needs an
//  instantiation that is not compiled, or when no device is there.
std::unique_ptr<Backend> makeCudaBackend(const SceneParameters& scene, const ParticleSet& fluid,
                                         const ParticleSet& boundary);

namespace detail
{
// friction: the Boundary Friction Force constants, nullptr for none.
using CudaMaker = std::unique_ptr<Backend> (*)(const SceneParameters&, const BoundaryFrictionForce*,
                                               const ParticleSet&, const ParticleSet&);
std::unique_ptr<Backend> makeCuda2DGaussian(const SceneParameters&, const BoundaryFrictionForce*, const ParticleSet&,
                                            const ParticleSet&);
std::unique_ptr<Backend> makeCuda2DWendlandC2(const SceneParameters&, const BoundaryFrictionForce*,
                                              const ParticleSet&, const ParticleSet&);
std::unique_ptr<Backend> makeCuda3DGaussian(const SceneParameters&, const BoundaryFrictionForce*, const ParticleSet&,
                                            const ParticleSet&);
std::unique_ptr<Backend> makeCuda3DWendlandC2(const SceneParameters&, const BoundaryFrictionForce*,
                                              const ParticleSet&, const ParticleSet&);
}
} // namespace sphFoam
