#include "CudaBackendFactory.H"

#include "CompiledOptions.H"

#include "solver/Backend.H"
#include "case/SceneParameters.H"

#include "error/error.H"

#include "CudaCheck.H"

#include <cuda_runtime.h>

#include <algorithm>

namespace sphFoam
{

void useCudaDevice(int index)
{
    const int n = cudaDeviceCount();
    if (n > 0) SPH_CUDA(cudaSetDevice(index % n));
}

int cudaDeviceCount()
{
    int n = 0;
    if (cudaGetDeviceCount(&n) != cudaSuccess)
    {
        cudaGetLastError();   // clear the sticky "no driver / no device" error
        return 0;
    }
    return n;
}

std::string cudaDeviceName()
{
    if (cudaDeviceCount() == 0) return "";
    cudaDeviceProp p;
    if (cudaGetDeviceProperties(&p, 0) != cudaSuccess) return "";
    return p.name;
}

std::size_t cudaDeviceMemoryUsed()
{
    std::size_t free = 0, total = 0;
    if (cudaMemGetInfo(&free, &total) != cudaSuccess) return 0;
    return total - free;
}

std::string cudaCompiledOptions()
{
    return describeCompiled(cudaOptions::Compiled{});
}

bool cudaSupports(const SceneParameters& s, std::string* why)
{
    if (compiles<cudaOptions::Compiled>(s) && (s.dimension == 2 || s.dimension == 3)) return true;
    if (why)
        *why = "the cuda back end has no instantiation for "
             + (s.dimension == 2 || s.dimension == 3 ? notCompiled(cudaOptions::Compiled{}, s)
                                                      : "dimension " + std::to_string(s.dimension))
             + "; compiled for the GPU: " + cudaCompiledOptions();
    return false;
}

std::unique_ptr<Backend> makeCudaBackend(const SceneParameters& s, const ParticleSet& fluid, const ParticleSet& boundary)
{
    std::string why;
    if (!cudaSupports(s, &why)) throw FatalError(why);
    if (cudaDeviceCount() == 0) throw FatalError("cuda back end: no CUDA device found (cudaGetDeviceCount = 0)");

    std::unique_ptr<Backend> b;
    pickOption(cudaOptions::Kernels{}, s.kernel, [&](auto k) {
        using KernelOpt = typename decltype(k)::type;
        b = s.dimension == 2 ? detail::makeCudaBackendFor<2, KernelOpt>(s, fluid, boundary)
                             : detail::makeCudaBackendFor<3, KernelOpt>(s, fluid, boundary);
        return true;
    });
    if (!b) throw FatalError("cuda back end: no instantiation for kernel '" + s.kernel + "' (cudaOptions::Kernels "
                             "lacks one that cudaOptions::Compiled holds)");
    return b;
}
} // namespace sphFoam
