// The CUDA back end's data layouts and its small per-particle kernels (the
// force evaluation's is CudaEvaluateKernel.cuh, the host class CudaBackend.cuh).
// Included by the CudaBackend*.cu files only (through CudaBackend.cuh).
#pragma once

#include "CellGrid.H"
#include "primitives/Vec3.H"
#include "sph/eos/Tait.H"
#include "sph/pair/FluidPair.H"

namespace sphFoam
{
namespace cudaKernels
{
constexpr int blockSize = 128;
//- Blocks an SM should hold of the force kernel: caps its registers (65536 /
//  (128 x minBlocks)) for occupancy. 0: no cap (56 registers, 56 % occupancy on
//  sm_90). CMake SPHFOAM_CUDA_MIN_BLOCKS, for measuring the trade against spills.
#if defined(SPHFOAM_CUDA_MIN_BLOCKS) && SPHFOAM_CUDA_MIN_BLOCKS > 0
#define SPH_EVALUATE_BOUNDS __launch_bounds__(blockSize, SPHFOAM_CUDA_MIN_BLOCKS)
#else
#define SPH_EVALUATE_BOUNDS __launch_bounds__(blockSize)
#endif
inline unsigned blocks(int n) { return unsigned((n + blockSize - 1) / blockSize); }

//- A fluid particle's values for its neighbours' pair terms, in cell order,
//  packed in two 16-byte words (v, rho) and (P/rho^2, c, m, m/rho): the loop
//  over candidates loads them with two vector loads.
template<class T> struct Packed4;
template<> struct Packed4<float> { using type = float4; };
template<> struct Packed4<double> { using type = double4_32a; };
using real4 = typename Packed4<real>::type;

struct alignas(16) PackedPoint
{
    real4 a, b;
    SPH_HD FluidPoint unpack() const { return FluidPoint{rvec(a.x, a.y, a.z), a.w, b.x, b.y, b.z, b.w}; }
};

//- Position relative to the lower corner of its cell (x, y, z, as real: exact
//  to a float ulp of the cell size however far from the origin), and the
//  cell's coordinate along x (w, as int bits; for the boundary cx*32 + patch).
//  Two particles' pair vector is rebuilt from these and the small integer
//  cell offsets of the visited row (NeighbourRow).
SPH_HD real4 cellRelative(const CellGrid& g, const dvec& x, int tag)
{
    int c[3];
    g.cellCoords(x, c);
    real4 p;
    p.x = real(x.x - (g.lo_[0] + c[0] * g.cs_[0]));
    p.y = real(x.y - (g.lo_[1] + c[1] * g.cs_[1]));
    p.z = real(x.z - (g.lo_[2] + c[2] * g.cs_[2]));
#ifdef __CUDA_ARCH__
    if constexpr (sizeof(real) == 4) p.w = __int_as_float(tag); else p.w = __longlong_as_double((long long)tag);
#else
    p.w = real(tag);
#endif
    return p;
}

SPH_HD int tagOf(const real4& p)
{
#ifdef __CUDA_ARCH__
    if constexpr (sizeof(real) == 4) return __float_as_int(p.w); else return int(__double_as_longlong(p.w));
#else
    return int(p.w);
#endif
}

static __global__ void cellKeyKernel(int n, CellGrid grid, const dvec* __restrict__ x, int* __restrict__ key,
                              int* __restrict__ index)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    key[i] = grid.cellIndex(x[i]);
    index[i] = i;
}

//- After the sort: the cell-ordered copies of what neighbours read (k is the
//  sorted position, i = sorted[k] the particle).
static __global__ void gatherPointsKernel(int n, CellGrid grid, TaitEquationOfState eos, const int* __restrict__ sorted,
                                          const dvec* __restrict__ x, const rvec* __restrict__ U,
                                          const real* __restrict__ rho, const real* __restrict__ mass,
                                          real4* __restrict__ pos, PackedPoint* __restrict__ points)
{
    const int k = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (k >= n) return;
    const int i = sorted[k];
    const dvec xi = x[i];
    const real r = rho[i];
    const real m = mass[i];
    const rvec v = U[i];
    const real P = eos.pressure(r);
    pos[k] = cellRelative(grid, xi, grid.axisCell(xi.x, 0));
    PackedPoint pp;
    pp.a = real4{v.x, v.y, v.z, r};
    pp.b = real4{P / (r * r), eos.soundSpeed(r), m, m / r};
    points[k] = pp;
}

//- The static boundary in cell order: cell-relative positions, w = cx*32 + patch.
static __global__ void packBoundaryKernel(int n, CellGrid grid, const dvec* __restrict__ x, const int* __restrict__ patch,
                                          real4* __restrict__ pos)
{
    const int j = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (j >= n) return;
    pos[j] = cellRelative(grid, x[j], grid.axisCell(x[j].x, 0) * 32 + patch[j]);
}

//- f(i) for every particle i < n: the update rules (BackendUpdates.H's
//  UpdateParticle), one thread a particle.
template<class F>
__global__ void forEachParticleKernel(int n, F f)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    f(i);
}

static __global__ void scaleVelocityKernel(int n, real f, rvec* __restrict__ U, rvec* __restrict__ v0)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    U[i] *= f;
    v0[i] *= f;
}

template<class T>
__global__ void gatherKernel(int n, const int* __restrict__ order, const T* __restrict__ in, T* __restrict__ out)
{
    const int k = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (k >= n) return;
    out[k] = in[order[k]];
}
} // namespace cudaKernels
} // namespace sphFoam
