// The device-wide steps every CudaBackend instantiation shares, compiled once
// (CudaPrimitives.cu, CUB from the toolkit's CCCL): the radix sort of
// (cell, index) and the cell starts of a sorted key array.
#pragma once

#include "DeviceArray.H"

#include <cuda_runtime.h>

namespace sphFoam
{
//- Per-particle terms of the step limits (squared |a| and |v|, as CpuBackend
//  takes them) and the pair count; reduced by max / max / max / sum (in the
//  evaluation kernel, warp by warp).
struct DeviceLimits
{
    float acc2 = 0, mu = 0, speed2 = 0;
    unsigned long long pairs = 0;
};

namespace cudaPrimitives
{
//- Where a double-buffer sort left its results (one of the two buffers each).
struct SortedPairs
{
    const int* keys;
    const int* values;
};

//- Stable radix sort of (keys, values) by the low endBit bits of the keys,
//  ping-ponging between each array and its alternate (CUB's DoubleBuffer: no
//  copy of the arrays in the scratch). Both inputs are overwritten.
//  On `stream` (capturable in a CUDA graph once temp is large enough).
SortedPairs sortPairs(int* keys, int* keysAlt, int* values, int* valuesAlt, int n, int endBit,
                      DeviceArray<unsigned char>& temp, cudaStream_t stream = 0);

//- cellStart[c] = first position of cell c in the sorted keys, c = 0..nCells
//  (cellStart[nCells] = n). Every entry is written.
void cellStarts(const int* sortedKeys, int n, int nCells, int* cellStart, cudaStream_t stream = 0);

//- Bits needed for keys 0..nCells-1 (at least 1).
int keyBits(int nCells);
} // namespace cudaPrimitives
} // namespace sphFoam
