#include "CudaOpenBoundary.H"

#include "TaggedId.H"

#include <cub/device/device_scan.cuh>

namespace sphFoam
{
namespace
{
constexpr int blockSize = 256;
unsigned blocks(int n) { return unsigned((n + blockSize - 1) / blockSize); }

//- count[i] = the particles i becomes; tally[0] += crossings, tally[1] += leavers.
__global__ void countKernel(int n, OpenBoundaryRule rule, const dvec* __restrict__ x, const std::int64_t* __restrict__ id,
                            int* __restrict__ count, int* __restrict__ tally)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    const int c = rule.outputs(x[i].x, id[i] >= inflowIdBit);
    count[i] = c;
    if (c == 2) atomicAdd(&tally[0], 1);
    if (c == 0) atomicAdd(&tally[1], 1);
}

__global__ void scatterKernel(int n, OpenBoundaryRule rule, const int* __restrict__ count, const int* __restrict__ offset,
                              const dvec* __restrict__ x, const rvec* __restrict__ U, const real* __restrict__ rho,
                              const real* __restrict__ mass, const std::int64_t* __restrict__ id, dvec* __restrict__ x2,
                              rvec* __restrict__ U2, real* __restrict__ rho2, real* __restrict__ mass2,
                              std::int64_t* __restrict__ id2)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n || count[i] == 0) return;
    int o = offset[i];
    std::int64_t tag = id[i];
    if (count[i] == 2)
    {
        // The successor on this lattice line (still a buffer particle: its
        // untagged id + idStep stays below the tag bit), then the crosser as fluid.
        dvec xf = x[i];
        xf.x -= rule.shift;
        x2[o] = xf;
        U2[o] = U[i];
        rho2[o] = rho[i];
        mass2[o] = mass[i];
        id2[o] = tag + rule.idStep;
        ++o;
        tag &= ~inflowIdBit;
    }
    x2[o] = x[i];
    U2[o] = U[i];
    rho2[o] = rho[i];
    mass2[o] = mass[i];
    id2[o] = tag;
}
} // namespace

int CudaOpenBoundaryExchange::apply(const OpenBoundaryRule& rule, int n, CudaFluidArrays fluid, long& entered, long& left)
{
    entered = left = 0;
    if (n == 0) return 0;
    count_.resize(std::size_t(n));
    offset_.resize(std::size_t(n));
    tally_.resize(2);
    SPH_CUDA(cudaMemset(tally_.data(), 0, tally_.bytes()));
    countKernel<<<blocks(n), blockSize>>>(n, rule, fluid.x.data(), fluid.id.data(), count_.data(), tally_.data());
    SPH_CUDA_LAUNCHED("openBoundary countKernel");
    std::size_t bytes = 0;
    SPH_CUDA(cub::DeviceScan::ExclusiveSum(nullptr, bytes, count_.data(), offset_.data(), n));
    if (scanTemp_.size() < bytes) scanTemp_.resize(bytes);
    bytes = scanTemp_.size();
    SPH_CUDA(cub::DeviceScan::ExclusiveSum(scanTemp_.data(), bytes, count_.data(), offset_.data(), n));
    int tally[2];
    SPH_CUDA(cudaMemcpy(tally, tally_.data(), sizeof tally, cudaMemcpyDeviceToHost));
    entered = tally[0];
    left = tally[1];
    const int next = n + tally[0] - tally[1];
    const std::size_t m = std::size_t(next);
    x_.resize(m);
    U_.resize(m);
    rho_.resize(m);
    mass_.resize(m);
    id_.resize(m);
    scatterKernel<<<blocks(n), blockSize>>>(n, rule, count_.data(), offset_.data(), fluid.x.data(), fluid.U.data(),
                                            fluid.rho.data(), fluid.mass.data(), fluid.id.data(), x_.data(), U_.data(),
                                            rho_.data(), mass_.data(), id_.data());
    SPH_CUDA_LAUNCHED("openBoundary scatterKernel");
    fluid.x.swap(x_);
    fluid.U.swap(U_);
    fluid.rho.swap(rho_);
    fluid.mass.swap(mass_);
    fluid.id.swap(id_);
    return next;
}
} // namespace sphFoam
