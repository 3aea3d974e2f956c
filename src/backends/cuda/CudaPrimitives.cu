#include "CudaPrimitives.H"

#include <cub/device/device_radix_sort.cuh>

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

SortedPairs sortPairs(int* keys, int* keysAlt, int* values, int* valuesAlt, int n, int endBit,
                      DeviceArray<unsigned char>& temp, cudaStream_t stream)
{
    if (n == 0) return SortedPairs{keys, values};
    cub::DoubleBuffer<int> k(keys, keysAlt), v(values, valuesAlt);
    std::size_t bytes = 0;
    SPH_CUDA(cub::DeviceRadixSort::SortPairs(nullptr, bytes, k, v, n, 0, endBit, stream));
    ensure(temp, bytes);
    bytes = temp.size();
    SPH_CUDA(cub::DeviceRadixSort::SortPairs(temp.data(), bytes, k, v, n, 0, endBit, stream));
    return SortedPairs{k.Current(), v.Current()};
}

void cellStarts(const int* sortedKeys, int n, int nCells, int* cellStart, cudaStream_t stream)
{
    const int threads = 256;
    cellStartKernel<<<(n + 1 + threads - 1) / threads, threads, 0, stream>>>(sortedKeys, n, nCells, cellStart);
    SPH_CUDA_LAUNCHED("cellStartKernel");
}

} // namespace sphFoam::cudaPrimitives
