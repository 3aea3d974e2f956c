// The CPU back end's side of the vector pair loop (VectorPairs.H): the cell
// list over cells of R/reach that the loop walks, the structure-of-arrays
// copy of the particles in its cell order, and each thread's sums; the steps
// are called by every thread of the back end's one parallel region:
//   prepare    (one thread) sizes the arrays
//   copyIn     (omp for) the particles into cell order
//   addPairs   (omp for over blocks(), any schedule) one block of sorted positions
//   ratesAt    (omp for, after a barrier) the blocks' sums of a position
// The sums are kept per block, a fixed number of them (twice the processors,
// fewer where memory asks), not per thread, and added in block order: the
// rates do not depend on how many threads ran or which took a block, so the
// thread count may change during a run (ThreadTuner) and restarts stay
// bit-identical. Blocks are taken dynamically: a thread that another job
// holds back leaves its next blocks to the others.
// Cells of R with the rows trimmed along x (reach 1): measured with fewer
// instructions than cells of R/2 (reach 2) in 2-D (dam break: 136 M against
// 163 M) and 3-D (periodic box: 958 M against 982 M): the finer rows' shorter
// ranges waste more of each vector at their ends than the trimming saves.
#pragma once

#include "VectorPairs.H"

#include "CellList.H"
#include "RowCursor.H"
#include "case/SceneParameters.H"
#include "sph/pair/FluidPoint.H"
#include "sph/timeStep/TimeStepLimits.H"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sphFoam
{
template<class Pair>
class VectorPairDriver
{
public:
    VectorPairDriver(const SceneParameters& scene, const Pair& pair) : pair_(pair)
    {
        isa_ = chosenVectorIsa();
        loop_ = vectorPairsFor<Pair>(isa_);
        if (!loop_) isa_ = VectorIsa::none;
        // Cells of R (reach 1): the back end's own grid, whose periodic axes
        // already have the 3 cells a reach of 1 needs.
        grid_ = CellGrid(scene.lower, scene.upper, scene.interactionRadius(), scene.dimension, scene.periodic);
        radius_ = std::sqrt(double(pair.kernel.support2())) * (1 + RowCursor::radiusMargin);
    }

    bool enabled() const { return loop_ != nullptr; }
    VectorIsa isa() const { return isa_; }
    const CellGrid& grid() const { return grid_; }
    CellList& cells() { return cells_; }

    //- The blocks of sorted positions (addPairs' argument: 0 .. blocks() - 1).
    int blocks() const { return blocks_; }

    //- Size the copies and the sums for n particles (one thread, inside the
    //  parallel region, before copyIn). Only the padding needs values: copyIn
    //  writes the rest.
    void prepare(int n)
    {
        // Twice the processors (a balance for dynamic taking), at most 256 MB
        // of sums (4 floats a particle a block), and not below one.
        const double perBlock = 16.0 * (double(n) + vectorPadding);
        blocks_ = std::max(1, std::min(2 * omp_get_num_procs(), int(256e6 / perBlock)));
        n_ = n;
        stride_ = std::size_t(n) + vectorPadding;
        for (std::vector<double>* a : {&x_, &y_, &z_})
        {
            a->resize(stride_);
            std::fill(a->begin() + n, a->end(), 0.0);
        }
        inputs_.resize(8 * stride_);
        for (int a = 0; a < 8; ++a)
            std::fill(inputs_.begin() + std::ptrdiff_t(a * stride_ + std::size_t(n)),
                      inputs_.begin() + std::ptrdiff_t((a + 1) * stride_), 0.0f);
        sums_.resize(std::size_t(blocks_));
        totals_.assign(std::size_t(blocks_), Totals{});
    }

    //- Sorted position m's particle (index sorted()[m]) into the copies.
    void copyIn(int m, const dvec& x, const FluidPoint& p)
    {
        x_[m] = x.x; y_[m] = x.y; z_[m] = x.z;
        float* in = inputs_.data() + m;
        const float values[8] = {float(p.v.x), float(p.v.y), float(p.v.z), float(p.rho), float(p.P), float(p.c), float(p.m), float(p.V)};
        for (int a = 0; a < 8; ++a) in[std::size_t(a) * stride_] = values[a];
    }

    //- Block b's sorted positions (contiguous) against their half of the
    //  trimmed rows, into the block's own sums.
    void addPairs(int b)
    {
        const std::size_t s = stride_;
        std::vector<float>& mine = sums_[std::size_t(b)];
        mine.assign(4 * s, 0.0f);
        const float* in = inputs_.data();
        const VectorPairArgs<Pair> a{&pair_, &grid_, cells_.cellStart().data(),
                                     VectorPairInputs{x_.data(), y_.data(), z_.data(), in, in + s, in + 2 * s, in + 3 * s,
                                                      in + 4 * s, in + 5 * s, in + 6 * s, in + 7 * s},
                                     radius_, reach_};
        VectorPairSums sums{mine.data(), mine.data() + s, mine.data() + 2 * s, mine.data() + 3 * s, 0.0f, 0};
        const long long begin = (long long)n_ * b / blocks_, end = (long long)n_ * (b + 1) / blocks_;
        loop_(a, int(begin), int(end), sums);
        totals_[std::size_t(b)] = Totals{sums.muMax, sums.pairs};
    }

    //- The rates at sorted position m: every block's sums added, in block
    //  order (muMax and pairs are left to addTotals).
    FluidRates ratesAt(int m) const
    {
        const std::size_t s = stride_, k = std::size_t(m);
        FluidRates r;
        for (const std::vector<float>& t : sums_)
        {
            r.acc += rvec(real(t[k]), real(t[s + k]), real(t[2 * s + k]));
            r.drho += real(t[3 * s + k]);
        }
        return r;
    }

    //- The viscous limit's max |mu| and the pair count of all blocks.
    void addTotals(StepLimits& limits) const
    {
        for (const Totals& t : totals_)
        {
            limits.maxMu = std::max(limits.maxMu, double(t.muMax));
            limits.pairs += std::uint64_t(t.pairs);
        }
    }

private:
    const Pair& pair_;
    VectorIsa isa_ = VectorIsa::none;
    VectorPairsFunction<Pair> loop_ = nullptr;
    const int reach_ = 1;   //!< cells of R (see the header comment)
    CellGrid grid_;
    double radius_ = 0;
    CellList cells_;
    int n_ = 0;
    int blocks_ = 1;
    std::vector<double> x_, y_, z_;          //!< positions in cell order, padded
    std::vector<float> inputs_;              //!< v, rho, P, c, m, V: 8 arrays of n + padding
    std::size_t stride_ = 0;                 //!< n + padding: one array of the copies or the sums
    std::vector<std::vector<float>> sums_;   //!< per block: acc, drho: 4 arrays of n + padding
    struct Totals
    {
        float muMax = 0;
        long long pairs = 0;
    };
    std::vector<Totals> totals_;             //!< per block
};
} // namespace sphFoam
