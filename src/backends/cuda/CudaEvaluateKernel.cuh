// The CUDA back end's force evaluation: one kernel, one thread per sorted
// position k (a fluid particle in cell order), in three parts:
//   fluidPairs   the rows of cells around it (RowCursor over cells of R/2:
//                x-rows merged and cut to the support sphere, 2.6 x fewer
//                candidates in 3-D than 3 x 3 x 3 cells of R) read pos/points
//                contiguously; the pair vector is rebuilt in float from the
//                cell-relative positions and small integer cell offsets; the
//                warp scans candidates in step and queues each lane's
//                neighbours in shared memory, then runs FluidPair::operator()
//                over the queues (gather: no atomics, the lanes busy)
//   wallPass     the walls over the boundary rows (sph/boundary/
//                WallInteraction.H, as the CPU's); acc and drho by particle index
//   reduceLimits the step limits reduced warp by warp into one accumulator
//                (atomics), which the host copies back (24 bytes)
// The parts are force-inlined: one kernel, as when it was one function.
#pragma once

#include "CudaKernels.cuh"
#include "CudaPrimitives.H"
#include "TaggedId.H"

#include "CellGrid.H"
#include "RowCursor.H"

#include "sph/boundary/WallInteraction.H"
#include "sph/pair/FluidPair.H"

#include <cstdint>

namespace sphFoam
{
namespace cudaKernels
{
//- The step limits of one evaluation, reduced on the device: max |a|^2, max mu,
//  max |v|^2 as the bits of non-negative floats (ordered as unsigned ints) and
//  the pair count.
struct LimitAccumulator
{
    unsigned acc2, mu, speed2;
    unsigned pad;
    unsigned long long pairs;
};

template<class Pair, class Friction>
struct EvaluateArgs
{
    int n;
    CellGrid grid;
    Pair pair;
    WallInteraction<Friction> wall;   //!< its Lennard-Jones table in device memory
    rvec g;
    RowGrid rows;                //!< the grid for the row cursor (float)
    int reach;                   //!< cells the search radius spans (cells of R / reach)
    float fluidRadius;           //!< trimming radius of the fluid rows (the support, + radiusMargin)
    float boundaryRadius;        //!< of the boundary rows (Lennard-Jones and friction ranges)
    const int* cellStart;        //!< fluid cells (this evaluation)
    const int* sorted;           //!< fluid indices in cell order
    const dvec* x;               //!< by particle index
    const std::int64_t* id;      //!< by particle index, tagged (encodeId)
    const real4* pos;            //!< by sorted position (cellRelative)
    const PackedPoint* points;   //!< by sorted position
    int nBoundary;
    const int* boundaryCellStart;
    const unsigned char* boundaryNear;   //!< by fluid cell: a boundary particle within reach cells
    const real4* boundaryPos;    //!< in cell order, w = cx*32 + patch
    rvec* acc;
    real* drho;
    LimitAccumulator* limits;
};

__device__ inline void warpMaxAtomic(unsigned* target, unsigned v)
{
    for (int o = 16; o > 0; o >>= 1) v = max(v, __shfl_xor_sync(0xffffffffu, v, o));
    if ((threadIdx.x & 31) == 0 && v) atomicMax(target, v);
}

//- A lane's neighbours found and not yet evaluated: the pair vector and B's
//  sorted position, in shared memory, lane-major (conflict-free).
struct alignas(sizeof(real) * 4) QueuedPair   // one vector store / load
{
    real x, y, z;
    int m;
};
constexpr int queueLength = sizeof(real) == 4 ? 16 : 8;   // 32 KB a block of 128 either way

//- The fluid neighbours of the lane's particle (A at sorted position k, in
//  cell c at pa). A lane's candidates are ~2.6 x its neighbours (trimmed
//  rows), so a pair body run per candidate as it is found (the first version)
//  left ~40 % of the lanes idle through it. Here each scan step tests one
//  candidate a lane and queues a neighbour; when a lane's queue is full, or
//  every lane is done, the warp runs the pair body over the queues with all
//  lanes busy but at the queues' uneven ends. Each lane still sums its
//  neighbours in the visit's order: the result is that of the simple loop.
//  Lanes past n (mine false) take part in the warp's votes with nothing to do.
template<class Pair, class Friction>
__device__ __forceinline__ FluidRates fluidPairs(const EvaluateArgs<Pair, Friction>& a,
                                                 QueuedPair (&queue)[queueLength][blockSize], int k, bool mine,
                                                 const int c[3], const real4& pa, const float lA[3], const FluidPoint& A)
{
    const unsigned full = 0xffffffffu;
    const int tid = int(threadIdx.x);
    const real support2 = a.pair.kernel.support2();
    FluidRates rates;
    RowCursor cur;
    bool more = mine && cur.start(a.rows, a.cellStart, c, lA, a.fluidRadius, a.reach);
    int queued = 0;
    for (;;)
    {
        const bool anyMore = __any_sync(full, more);
        if (more)
        {
            const int m = cur.m;
            const real4 pb = a.pos[m];
            const rvec r = cur.off.pairVector(pa, pb, tagOf(pb));
            if (magSqr(r) < support2 && m != k) queue[queued++][tid] = QueuedPair{r.x, r.y, r.z, m};
            if (++cur.m == cur.end) more = cur.next(a.rows, a.cellStart);
        }
        if (anyMore && !__any_sync(full, queued == queueLength)) continue;
        const int longest = __reduce_max_sync(full, unsigned(queued));
        for (int j = 0; j < longest; ++j)
            if (j < queued)
            {
                const QueuedPair q = queue[j][tid];
                const rvec r(q.x, q.y, q.z);
                a.pair(A, a.points[q.m].unpack(), r, magSqr(r), rates);
            }
        queued = 0;
        if (!anyMore) break;
    }
    return rates;
}

//- After the fluid pairs of particle i (in cell c at pa): gravity,
//  Lennard-Jones and friction over the boundary rows, the inlet's and the
//  ghosts' masks (WallInteraction); its rates stored, its terms of the limits.
template<class Pair, class Friction>
__device__ __forceinline__ DeviceLimits wallPass(const EvaluateArgs<Pair, Friction>& a, int i, const int c[3],
                                                 const real4& pa, const float lA[3], const FluidPoint& A,
                                                 const FluidRates& rates)
{
    WallSum walls = a.wall.begin(rates, a.g);
    RowCursor bc;
    if (a.nBoundary > 0 && a.boundaryNear[a.grid.cellIndex(c[0], c[1], c[2])]
        && bc.start(a.rows, a.boundaryCellStart, c, lA, a.boundaryRadius, a.reach))
        do
        {
            for (int j = bc.m; j < bc.end; ++j)
            {
                const real4 pb = a.boundaryPos[j];
                const int tag = tagOf(pb);
                const rvec r = bc.off.pairVector(pa, pb, tag >> 5);
                a.wall.add(walls, r, magSqr(r), tag & 31);
            }
        } while (bc.next(a.rows, a.boundaryCellStart));
    const std::int64_t tag = a.id[i];
    const WallFinished f = a.wall.finish(walls, rates, A.v, tag >= inflowIdBit, tag < 0);
    a.acc[i] = f.acc;
    a.drho[i] = f.drho;
    DeviceLimits l;
    if (f.limits)
    {
        l.acc2 = f.acc2;
        l.mu = f.mu;
        l.speed2 = f.speed2;
        l.pairs = f.pairs;
    }
    return l;
}

//- One atomic per warp and limit (no per-particle array, no second pass).
__device__ __forceinline__ void reduceLimits(LimitAccumulator* target, const DeviceLimits& l)
{
    warpMaxAtomic(&target->acc2, __float_as_uint(float(l.acc2)));
    warpMaxAtomic(&target->mu, __float_as_uint(float(l.mu)));
    warpMaxAtomic(&target->speed2, __float_as_uint(float(l.speed2)));
    unsigned long long pairs = l.pairs;
    for (int o = 16; o > 0; o >>= 1) pairs += __shfl_xor_sync(0xffffffffu, pairs, o);
    if ((threadIdx.x & 31) == 0 && pairs) atomicAdd(&target->pairs, pairs);
}

template<class Pair, class Friction>
__global__ void SPH_EVALUATE_BOUNDS evaluateKernel(const EvaluateArgs<Pair, Friction> a)
{
    __shared__ QueuedPair queue[queueLength][blockSize];
    const int k = int(blockIdx.x * blockDim.x + threadIdx.x);
    const bool mine = k < a.n;
    const int i = mine ? a.sorted[k] : 0;
    int c[3] = {0, 0, 0};
    real4 pa{};
    FluidPoint A{};
    if (mine)
    {
        a.grid.cellCoords(a.x[i], c);
        pa = a.pos[k];
        A = a.points[k].unpack();
    }
    const float lA[3] = {float(pa.x), float(pa.y), float(pa.z)};

    const FluidRates rates = fluidPairs(a, queue, k, mine, c, pa, lA, A);
    DeviceLimits l;
    if (mine) l = wallPass(a, i, c, pa, lA, A, rates);
    reduceLimits(a.limits, l);
}
} // namespace cudaKernels
} // namespace sphFoam
