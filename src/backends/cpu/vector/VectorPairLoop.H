// The vector pair loop: one particle against W candidates at a time (W = the
// float lanes of the instruction set the including file compiles for), the
// pair's terms those of src/sph instantiated on the vector type
// (FluidPair::terms/addTo with T = simd<float>, sph/math/simdLanes.H).
//
// Each unordered pair once (Newton's third law), over forEachTrimmedRow's
// rows of cells of R/reach cut to the sphere of radius R, halved: the rows
// above the particle's (dz > 0, or dz = 0 and dy > 0) whole, and of its own
// row the sorted positions after its own. A pair {i, j} within R lies in
// both particles' trimmed visits (the trimming only leaves out what is
// farther than R), so exactly one of them meets it in its half.
//
// A row is a contiguous range of sorted positions, so the W candidates are W
// consecutive positions: plain vector loads of their data, and their share of
// the pair (the B side) added to the thread's sums with vector loads and
// stores. Lanes past the range or outside the support have their terms set to
// zero before they are added (select, not a multiply: nothing they hold can
// reach a sum). The particle's own share is summed in registers and reduced
// once.
//
// Included by VectorPairsAvx2.C and VectorPairsAvx512.C only, each with its
// own SPHFOAM_VECTOR_NAMESPACE: the two compilations never share a symbol
// (the entry point is flattened, so nothing it calls is emitted out of line;
// tests/style checks the objects' symbols).
#pragma once

#include "VectorPairs.H"

#include "TrimmedRows.H"
#include "sph/math/simdLanes.H"
#include "sph/pair/FluidPair.H"

#ifndef SPHFOAM_VECTOR_NAMESPACE
#error "define SPHFOAM_VECTOR_NAMESPACE before including VectorPairLoop.H"
#endif

namespace sphFoam::SPHFOAM_VECTOR_NAMESPACE
{
using V = stdx::native_simd<float>;
using VD = stdx::fixed_size_simd<double, V::size()>;
using Mask = V::mask_type;
constexpr int lanes = int(V::size());
static_assert(lanes <= vectorPadding, "vectorPadding must cover one vector");

inline V load(const float* p) { return V(p, stdx::element_aligned); }
inline VD loadDouble(const double* p) { return VD(p, stdx::element_aligned); }

//- The pair vectors x_i - (x_m + shift) of positions m..m+W-1, in double then
//  rounded to real as the scalar loop does.
inline Vec3<V> pairVectors(const VectorPairInputs& in, int m, const dvec& xs)
{
    return Vec3<V>(stdx::static_simd_cast<V>(VD(xs.x) - loadDouble(in.x + m)),
                   stdx::static_simd_cast<V>(VD(xs.y) - loadDouble(in.y + m)),
                   stdx::static_simd_cast<V>(VD(xs.z) - loadDouble(in.z + m)));
}

inline FluidPointOf<V> candidates(const VectorPairInputs& in, int m)
{
    return FluidPointOf<V>{Vec3<V>(load(in.vx + m), load(in.vy + m), load(in.vz + m)), load(in.rho + m),
                           load(in.P + m), load(in.c + m), load(in.m + m), load(in.V + m)};
}

//- The terms of lanes outside `inside` set to zero: F and C carry every
//  acceleration and density term, D the diffusion, L the physical viscosity.
template<class Pair>
void keepLanes(PairTermsOf<V>& t, const Mask& inside)
{
    using L = Lanes<V>;
    t.F = L::select(inside, t.F, V(0));
    t.C = L::select(inside, t.C, V(0));
    t.muAbs = L::select(inside, t.muAbs, V(0));
    if constexpr (decltype(Pair::diffusion)::enabled) t.D = L::select(inside, t.D, V(0));
    if constexpr (decltype(Pair::viscosity)::alongVelocity) t.L = L::select(inside, t.L, V(0));
}

//- Add a vector of B-side rates to the sums at positions m..m+W-1 (the
//  y components only in 3-D: zero in the x-z plane of a 2-D run).
template<bool ThreeD>
void addToSums(const VectorPairSums& s, int m, const FluidRatesOf<V>& b)
{
    (load(s.ax + m) + b.acc.x).copy_to(s.ax + m, stdx::element_aligned);
    if constexpr (ThreeD) (load(s.ay + m) + b.acc.y).copy_to(s.ay + m, stdx::element_aligned);
    (load(s.az + m) + b.acc.z).copy_to(s.az + m, stdx::element_aligned);
    (load(s.drho + m) + b.drho).copy_to(s.drho + m, stdx::element_aligned);
}

template<bool ThreeD, class Pair>
void pairsOf(const VectorPairArgs<Pair>& a, int kBegin, int kEnd, VectorPairSums& s)
{
    const Pair& pair = *a.pair;
    const CellGrid& g = *a.grid;
    const VectorPairInputs& in = a.in;
    const V support2 = pair.kernel.support2();
    const V lane([](auto l) { return float(l); });
    const dvec lower = g.lower();
    V muMax = s.muMax;
    long long pairs = 0;
    for (int k = kBegin; k < kEnd; ++k)
    {
        const dvec xi(in.x[k], in.y[k], in.z[k]);
        int c[3];
        g.cellCoords(xi, c);
        const double l[3] = {xi.x - (lower.x + c[0] * g.cellSize(0)), xi.y - (lower.y + c[1] * g.cellSize(1)),
                             xi.z - (lower.z + c[2] * g.cellSize(2))};
        const FluidPointOf<V> A{Vec3<V>(in.vx[k], in.vy[k], in.vz[k]), in.rho[k], in.P[k], in.c[k], in.m[k], in.V[k]};
        FluidRatesOf<V> rates;
        forEachTrimmedRow<true>(g, a.cellStart, c, l, a.radius, a.reach, [&](const NeighbourRow& row)
        {
            const bool own = row.dz == 0 && row.dy == 0;
            const int begin = own && row.begin <= k ? k + 1 : row.begin;
            const dvec xs = xi - row.shift;
            for (int m = begin; m < row.end; m += lanes)
            {
                const Vec3<V> r = pairVectors(in, m, xs);
                const V r2 = magSqr(r);
                const Mask inside = r2 < support2 && lane < float(row.end - m);
                if (stdx::none_of(inside)) continue;
                PairTermsOf<V> t = pair.terms(A, candidates(in, m), r, r2);
                keepLanes<Pair>(t, inside);
                pair.addTo(t, real(1), candidates(in, m), r, rates);
                FluidRatesOf<V> onB;
                pair.addTo(t, real(-1), A, r, onB);
                addToSums<ThreeD>(s, m, onB);
                pairs += stdx::popcount(inside);
            }
        });
        s.ax[k] += stdx::reduce(rates.acc.x);
        if constexpr (ThreeD) s.ay[k] += stdx::reduce(rates.acc.y);
        s.az[k] += stdx::reduce(rates.acc.z);
        s.drho[k] += stdx::reduce(rates.drho);
        muMax = stdx::max(muMax, rates.muMax);
    }
    s.muMax = stdx::hmax(muMax);
    s.pairs += 2 * pairs;
}

//- The entry point (VectorPairsFunction): the 2-D loop leaves the y sums alone.
template<class Pair>
__attribute__((flatten)) void pairs(const VectorPairArgs<Pair>& a, int kBegin, int kEnd, VectorPairSums& s)
{
    if (a.grid->dimension() == 3) pairsOf<true>(a, kBegin, kEnd, s);
    else pairsOf<false>(a, kBegin, kEnd, s);
}
} // namespace sphFoam::SPHFOAM_VECTOR_NAMESPACE
