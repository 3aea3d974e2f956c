#include "CudaPrimitives.H"

#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_reduce.cuh>

namespace sphFoam::cudaPrimitives
{
namespace
{
__global__ void cellStartKernel(const int* __restrict__ key, int n, int nCells, int* __restrict__ cellStart)
{
    const int k = int(blockIdx.x * blockDim.x + threadIdx.x);   // k = 0..n
    if (k > n) return;
    const int prev = k > 0 ? key[k - 1] : -1;
    const int cur = k < n ? key[k] : nCells;
    for (int c = prev + 1; c <= cur; ++c) cellStart[c] = k;
}

struct CombineLimits
{
    __host__ __device__ DeviceLimits operator()(const DeviceLimits& a, const DeviceLimits& b) const
    {
        DeviceLimits r;
        r.acc2 = a.acc2 > b.acc2 ? a.acc2 : b.acc2;
        r.mu = a.mu > b.mu ? a.mu : b.mu;
        r.speed2 = a.speed2 > b.speed2 ? a.speed2 : b.speed2;
        r.pairs = a.pairs + b.pairs;
        return r;
    }
};

void ensure(DeviceArray<unsigned char>& temp, std::size_t bytes)
{
    if (temp.size() < bytes) temp.resize(bytes);
}
} // namespace

int keyBits(int nCells)
{
    int bits = 1;
    while (bits < 31 && (1 << bits) < nCells) ++bits;
    return bits;
}

void sortPairs(const int* keysIn, int* keysOut, const int* valuesIn, int* valuesOut, int n, int endBit,
               DeviceArray<unsigned char>& temp)
{
    if (n == 0) return;
    std::size_t bytes = 0;
    SPH_CUDA(cub::DeviceRadixSort::SortPairs(nullptr, bytes, keysIn, keysOut, valuesIn, valuesOut, n, 0, endBit));
    ensure(temp, bytes);
    bytes = temp.size();
    SPH_CUDA(cub::DeviceRadixSort::SortPairs(temp.data(), bytes, keysIn, keysOut, valuesIn, valuesOut, n, 0, endBit));
}

void cellStarts(const int* sortedKeys, int n, int nCells, int* cellStart)
{
    const int threads = 256;
    cellStartKernel<<<(n + 1 + threads - 1) / threads, threads>>>(sortedKeys, n, nCells, cellStart);
    SPH_CUDA_LAUNCHED("cellStartKernel");
}

void reduceLimits(const DeviceLimits* in, int n, DeviceLimits* deviceOut, DeviceArray<unsigned char>& temp)
{
    std::size_t bytes = 0;
    SPH_CUDA(cub::DeviceReduce::Reduce(nullptr, bytes, in, deviceOut, n, CombineLimits(), DeviceLimits()));
    ensure(temp, bytes);
    bytes = temp.size();
    SPH_CUDA(cub::DeviceReduce::Reduce(temp.data(), bytes, in, deviceOut, n, CombineLimits(), DeviceLimits()));
}
} // namespace sphFoam::cudaPrimitives
