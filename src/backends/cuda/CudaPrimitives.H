// The device-wide steps every CudaBackend instantiation shares, compiled once
// (CudaPrimitives.cu, CUB from the toolkit's CCCL): the radix sort of
// (cell, index), the cell starts of a sorted key array, and the reduction of
// the per-particle step limits.
#pragma once

#include "DeviceArray.H"

namespace sphFoam
{
//- Per-particle terms of the step limits (squared |a| and |v|, as CpuBackend
//  takes them) and the pair count; reduced by max / max / max / sum.
struct DeviceLimits
{
    float acc2 = 0, mu = 0, speed2 = 0;
    unsigned long long pairs = 0;
};

namespace cudaPrimitives
{
//- Stable radix sort of (keysIn, valuesIn) by the low endBit bits of the keys.
void sortPairs(const int* keysIn, int* keysOut, const int* valuesIn, int* valuesOut, int n, int endBit,
               DeviceArray<unsigned char>& temp);

//- cellStart[c] = first position of cell c in the sorted keys, c = 0..nCells
//  (cellStart[nCells] = n). Every entry is written.
void cellStarts(const int* sortedKeys, int n, int nCells, int* cellStart);

//- Reduce n per-particle limits into *deviceOut (device memory).
void reduceLimits(const DeviceLimits* in, int n, DeviceLimits* deviceOut, DeviceArray<unsigned char>& temp);

//- Bits needed for keys 0..nCells-1 (at least 1).
int keyBits(int nCells);
} // namespace cudaPrimitives
} // namespace sphFoam
