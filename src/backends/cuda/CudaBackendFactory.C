#include "CudaBackendFactory.H"

#include "CpuBackendDispatch.H"   // detail::makeFriction: the friction constants, one place for both back ends

#include "solver/Backend.H"
#include "solver/SceneParameters.H"

#include "error/error.H"

#include "CudaCheck.H"

#include <cuda_runtime.h>

#include <algorithm>

namespace sphFoam
{
namespace
{
std::string joined(const std::vector<std::string>& v)
{
    std::string s;
    for (const auto& w : v) s += (s.empty() ? "" : ", ") + w;
    return s;
}

bool contains(const std::vector<std::string>& v, const std::string& w)
{
    return std::find(v.begin(), v.end(), w) != v.end();
}
} // namespace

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

const std::vector<std::string>& cudaCompiledKernels()
{
    static const std::vector<std::string> k{"gaussian", "wendlandC2"};
    return k;
}

const std::vector<std::string>& cudaCompiledDiffusions()
{
    static const std::vector<std::string> d{"none", "fourtakas"};
    return d;
}

bool cudaSupports(const SceneParameters& s, std::string* why)
{
    std::string reason;
    if (!contains(cudaCompiledKernels(), s.kernel)) reason = "kernel '" + s.kernel + "'";
    else if (!contains(cudaCompiledDiffusions(), s.densityDiffusion))
        reason = "density diffusion '" + s.densityDiffusion + "'";
    else if (s.viscosity != "artificial") reason = "viscosity '" + s.viscosity + "'";
    else if (s.dimension != 2 && s.dimension != 3) reason = "dimension " + std::to_string(s.dimension);
    if (reason.empty()) return true;
    if (why)
        *why = "the cuda back end has no instantiation for " + reason + "; compiled for the GPU: dimension 2, 3 x kernel "
             + joined(cudaCompiledKernels()) + " x density diffusion " + joined(cudaCompiledDiffusions())
             + " x friction none, boundaryFrictionForce (viscosity artificial)";
    return false;
}

std::unique_ptr<Backend> makeCudaBackend(const SceneParameters& s, const ParticleSet& fluid, const ParticleSet& boundary)
{
    std::string why;
    if (!cudaSupports(s, &why)) throw FatalError(why);
    if (cudaDeviceCount() == 0) throw FatalError("cuda back end: no CUDA device found (cudaGetDeviceCount = 0)");

    BoundaryFrictionForce friction;
    const bool withFriction = s.anyFriction();
    if (withFriction) friction = detail::makeFriction(s);
    const BoundaryFrictionForce* f = withFriction ? &friction : nullptr;

    const bool gaussian = s.kernel == "gaussian";
    if (s.dimension == 2)
        return gaussian ? detail::makeCuda2DGaussian(s, f, fluid, boundary) : detail::makeCuda2DWendlandC2(s, f, fluid, boundary);
    return gaussian ? detail::makeCuda3DGaussian(s, f, fluid, boundary) : detail::makeCuda3DWendlandC2(s, f, fluid, boundary);
}
} // namespace sphFoam
