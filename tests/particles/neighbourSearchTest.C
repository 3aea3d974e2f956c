// The cell-linked neighbour search against brute force (minimum image).
#include "CellList.H"
#include "NeighbourCases.H"
#include "RowCursor.H"
#include "TrimmedRows.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace sphFoam;
using namespace neighbourCases;

namespace
{
void checkSets(const Case& c, const CellGrid& grid, const std::vector<dvec>& x,
               const std::vector<dvec>& xb, bool inCellOrder);

void checkAgainstBruteForce(const Case& c, unsigned seed)
{
    SCOPED_TRACE(c.name + ", seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const CellGrid grid(c.lower, c.upper, c.radius, c.dimension, c.periodic);
    for (int a = 0; a < 3; ++a)
    {
        if (c.periodic[a])
        {
            EXPECT_GE(grid.nCells(a), 3);
            EXPECT_GE(grid.cellSize(a), c.radius);
            EXPECT_NEAR(grid.cellSize(a)*grid.nCells(a), c.upper[a] - c.lower[a], 1e-12);
        }
    }

    // Same set, and a second (e.g. boundary) set queried by the first; then both
    // again once sorted by cell (the visit without indirection).
    std::vector<dvec> x = randomPositions(c, c.n, rng);
    std::vector<dvec> xb = randomPositions(c, c.n/2, rng);
    checkSets(c, grid, x, xb, false);

    for (std::vector<dvec>* v : {&x, &xb})
    {
        CellList cl;
        cl.build(*v, grid);
        std::vector<dvec> y(v->size());
        for (std::size_t k = 0; k < y.size(); ++k) y[k] = (*v)[cl.order()[k]];
        v->swap(y);
    }
    checkSets(c, grid, x, xb, true);
}

void checkSets(const Case& c, const CellGrid& grid, const std::vector<dvec>& x,
               const std::vector<dvec>& xb, bool inCellOrder)
{
    SCOPED_TRACE(inCellOrder ? "in cell order" : "unsorted");
    for (int pass = 0; pass < 2; ++pass)
    {
        const bool sameSet = pass == 0;
        const std::vector<dvec>& target = sameSet ? x : xb;
        CellList cl;
        cl.build(target, grid);
        EXPECT_EQ(cl.inCellOrder(), inCellOrder);
        ASSERT_EQ(cl.nCells(), grid.nCells());
        ASSERT_EQ(cl.cellStart().back(), int(target.size()));

        std::vector<dvec> bruteShift;
        const PairSet expected = brutePairs(c, x, target, sameSet, &bruteShift);

        PairSet found;
        std::vector<dvec> foundShift;
        const double r2 = c.radius*c.radius;
        std::size_t duplicates = 0;
        for (int i = 0; i < int(x.size()); ++i)
        {
            std::vector<int> visited;
            std::vector<std::pair<int, dvec>> near;
            cl.forEachNeighbour(x[i], [&](int j, const dvec& shift)
            {
                visited.push_back(j);
                if (sameSet && j == i) return;
                if (magSqr(x[i] - (target[j] + shift)) < r2)
                {
                    near.emplace_back(j, shift);
                }
            });
            std::sort(visited.begin(), visited.end());
            duplicates += visited.end() - std::unique(visited.begin(), visited.end());
            if (sameSet)
            {
                EXPECT_TRUE(std::binary_search(visited.begin(), visited.end(), i)) << "i = " << i;
            }
            std::sort(near.begin(), near.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
            for (const auto& [j, s] : near)
            {
                found.emplace_back(i, j);
                foundShift.push_back(s);
            }
        }
        EXPECT_EQ(duplicates, 0u) << "a candidate was visited twice";
        ASSERT_EQ(found.size(), expected.size()) << (sameSet ? "same set" : "other set");
        int shown = 0;
        for (std::size_t k = 0; k < found.size(); ++k)
        {
            if (found[k] != expected[k] && shown++ < 5)
            {
                ADD_FAILURE() << "pair " << k << ": found (" << found[k].first << "," << found[k].second
                              << ") expected (" << expected[k].first << "," << expected[k].second << ")";
            }
            if (found[k] == expected[k])
            {
                const dvec ds = foundShift[k] - bruteShift[k];
                EXPECT_EQ(magSqr(ds), 0.0) << "shift of pair (" << found[k].first << "," << found[k].second << ")";
            }
        }
        EXPECT_GT(expected.size(), 0u);

        const std::size_t counted = cl.countPairs(x, target, c.radius, sameSet);
        EXPECT_EQ(counted, expected.size());
    }
}

} // namespace

class NeighbourSearch : public ::testing::TestWithParam<Case> {};

TEST_P(NeighbourSearch, matchesBruteForce)
{
    for (unsigned seed : {1u, 7u, 42u, 2024u})
    {
        checkAgainstBruteForce(GetParam(), seed);
    }
}

INSTANTIATE_TEST_SUITE_P(Particles, NeighbourSearch, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// The 2 km case with particles crowded at both ends of the period, so that most
// pairs cross the periodic seam.
TEST(NeighbourSearch, seamOfA2kmPeriod)
{
    const CellGrid grid(dvec(0, 0, 0), dvec(2000, 0, 0.2), 0.03, 2, {true, false, false});
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<dvec> x(1500);
    for (dvec& xi : x)
    {
        xi.x = u(rng) < 0.5 ? 0.15*u(rng) : 2000 - 0.15*u(rng);
        xi.z = 0.2*u(rng);
    }
    CellList cl;
    cl.build(x, grid);
    std::size_t brute = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (std::size_t j = 0; j < x.size(); ++j)
        {
            if (i != j && magSqr(grid.minimumImage(x[i] - x[j])) < 0.03*0.03) ++brute;
        }
    }
    EXPECT_GT(brute, 0u);
    EXPECT_EQ(cl.countPairs(x, x, 0.03, true), brute);
}

// Rows along x are merged: at most 3 ranges per visit in 2-D away from a
// periodic seam, 9 in 3-D.
TEST(NeighbourSearch, mergedRows)
{
    const CellGrid g2(dvec(0, 0, 0), dvec(1, 0, 1), 0.1, 2, {true, false, false});
    std::vector<dvec> x;
    for (int i = 0; i < 100; ++i)
        for (int k = 0; k < 100; ++k)
            x.emplace_back(0.01*i + 0.005, 0, 0.01*k + 0.005);
    CellList cl;
    cl.build(x, g2);
    int ranges = 0;
    cl.forEachNeighbourRange(dvec(0.55, 0, 0.55), [&](int, int, const dvec&) { ++ranges; });
    EXPECT_EQ(ranges, 3);
    ranges = 0;
    cl.forEachNeighbourRange(dvec(0.01, 0, 0.55), [&](int, int, const dvec&) { ++ranges; });
    EXPECT_EQ(ranges, 6);   // split by the periodic seam
    ranges = 0;
    cl.forEachNeighbourRange(dvec(0.55, 0, 0.01), [&](int, int, const dvec&) { ++ranges; });
    EXPECT_EQ(ranges, 2);   // bottom row of the box
}

// The row offsets of forEachNeighbourRow rebuild the pair vector from positions
// relative to each particle's cell corner (the CUDA back end's float copies):
// xi - (xj + shift) equals (li - lj) - ((cx_j + xWrap - cx_i) csx, dy csy, dz csz)
// for every candidate, on fully periodic and walled 3-D grids and a 2-D channel
// whose seam is crossed, with particles outside the box (clamped cells) too.
TEST(NeighbourSearch, rowOffsetsRebuildThePairVector)
{
    struct Case { dvec lo, hi; int dim; std::array<bool, 3> periodic; };
    const Case cases[] = {
        {dvec(0, 0, 0), dvec(1, 1, 1), 3, {true, true, true}},
        {dvec(-0.3, 0.1, 0), dvec(0.9, 0.8, 0.7), 3, {false, true, false}},
        {dvec(0, 0, -0.1), dvec(2000, 0, 1.2), 2, {true, false, false}},
    };
    std::mt19937 gen(11);
    for (const Case& c : cases)
    {
        const CellGrid g(c.lo, c.hi, 0.1, c.dim, c.periodic);
        std::uniform_real_distribution<double> u(-0.05, 1.05);
        std::vector<dvec> x;
        for (int i = 0; i < 3000; ++i)
        {
            dvec p(c.lo.x + u(gen) * (c.hi.x - c.lo.x), c.dim == 3 ? c.lo.y + u(gen) * (c.hi.y - c.lo.y) : 0.0,
                   c.lo.z + u(gen) * (c.hi.z - c.lo.z));
            if (c.hi.x > 100) p.x = c.lo.x + (u(gen) < 0.5 ? 0.3 * u(gen) : c.hi.x - 0.3 * u(gen));   // near the seam
            g.wrap(p);
            x.push_back(p);
        }
        CellList cl;
        cl.build(x, g);
        const auto local = [&](const dvec& p, int a, int cell) {
            const double v = a == 0 ? p.x : (a == 1 ? p.y : p.z);
            return v - (g.lo_[a] + cell * g.cs_[a]);
        };
        double worst = 0;
        std::size_t visited = 0;
        for (std::size_t i = 0; i < x.size(); i += 7)
        {
            int ci[3];
            g.cellCoords(x[i], ci);
            forEachNeighbourRow(g, cl.cellStart().data(), ci, [&](const NeighbourRow& row) {
                for (int m = row.begin; m < row.end; ++m)
                {
                    const dvec& xj = x[cl.sorted()[m]];
                    int cj[3];
                    g.cellCoords(xj, cj);
                    const dvec expected = x[i] - (xj + row.shift);
                    const dvec rebuilt(local(x[i], 0, ci[0]) - local(xj, 0, cj[0]) - (cj[0] + row.xWrap - ci[0]) * g.cs_[0],
                                       local(x[i], 1, ci[1]) - local(xj, 1, cj[1]) - row.dy * g.cs_[1],
                                       local(x[i], 2, ci[2]) - local(xj, 2, cj[2]) - row.dz * g.cs_[2]);
                    worst = std::max(worst, std::sqrt(magSqr(expected - rebuilt)));
                    ++visited;
                }
            });
        }
        EXPECT_GT(visited, 1000u);
        // double round-off of positions up to 2 km: 1e-9 m is ~1e7 ulps at 1 m
        // and far below any shift (>= one cell, 0.1 m) a wrong offset would give.
        EXPECT_LT(worst, 1e-9) << "grid of dimension " << c.dim << " up to x = " << c.hi.x;
    }
}

// forEachTrimmedRow over cells of R/2 (reach 2) and R/3 (reach 3) finds
// exactly the brute-force neighbours within R (minimum image on periodic axes),
// each once, on periodic and walled grids in 2-D and 3-D, with particles outside
// the box in clamped cells; and it visits fewer candidates than the full rows.
namespace
{
//- Grids for the trimmed visits: periodic and walled, 2-D and 3-D, cells of
//  R/2 and R/3, one far from the origin.
struct TrimCase { dvec lo, hi; int dim; std::array<bool, 3> periodic; int reach; };
const TrimCase trimCases[] = {
    {dvec(0, 0, 0), dvec(1, 1, 1), 3, {true, true, true}, 2},
    {dvec(-0.3, 0.1, 0), dvec(0.9, 0.8, 0.7), 3, {false, true, false}, 2},
    {dvec(0, 0, 0), dvec(1.2, 1, 0.9), 3, {true, false, true}, 3},
    {dvec(0, 0, -0.1), dvec(2, 0, 1.2), 2, {true, false, false}, 2},
    {dvec(1000, 0, 0), dvec(1002, 0, 1), 2, {true, false, false}, 2},
    {dvec(0, 0, 0), dvec(1, 0, 1), 2, {false, false, false}, 3},
};

//- n uniform points over the box widened by 5 % each side (clamped cells), wrapped.
std::vector<dvec> randomPoints(const TrimCase& c, const CellGrid& g, std::mt19937& gen, int n)
{
    std::uniform_real_distribution<double> u(-0.05, 1.05);
    std::vector<dvec> x;
    for (int i = 0; i < n; ++i)
    {
        dvec p(c.lo.x + u(gen) * (c.hi.x - c.lo.x), c.dim == 3 ? c.lo.y + u(gen) * (c.hi.y - c.lo.y) : 0.0,
               c.lo.z + u(gen) * (c.hi.z - c.lo.z));
        g.wrap(p);
        x.push_back(p);
    }
    return x;
}
} // namespace

TEST(NeighbourSearch, trimmedRowsAreExactAndFewer)
{
    const double R = 0.1;
    std::mt19937 gen(3);
    for (const TrimCase& c : trimCases)
    {
        const CellGrid g(c.lo, c.hi, R / c.reach, c.dim, c.periodic);
        const CellGrid gFull(c.lo, c.hi, R, c.dim, c.periodic);
        const std::vector<dvec> x = randomPoints(c, g, gen, 2500);
        CellList cl, full;
        cl.build(x, g);
        full.build(x, gFull);
        std::size_t trimmed = 0, untrimmed = 0, missed = 0, extra = 0, twice = 0;
        for (std::size_t i = 0; i < x.size(); i += 5)
        {
            std::vector<int> brute;
            for (std::size_t j = 0; j < x.size(); ++j)
                if (j != i && magSqr(g.minimumImage(x[i] - x[j])) < R * R) brute.push_back(int(j));
            int ci[3];
            g.cellCoords(x[i], ci);
            double l[3];
            for (int a = 0; a < 3; ++a)
                l[a] = (a == 0 ? x[i].x : (a == 1 ? x[i].y : x[i].z)) - (g.lo_[a] + ci[a] * g.cs_[a]);
            std::vector<int> found;
            forEachTrimmedRow(g, cl.cellStart().data(), ci, l, R, c.reach, [&](const NeighbourRow& row) {
                for (int m = row.begin; m < row.end; ++m)
                {
                    ++trimmed;
                    const int j = cl.sorted()[m];
                    if (j != int(i) && magSqr(x[i] - (x[j] + row.shift)) < R * R) found.push_back(j);
                }
            });
            full.forEachNeighbourRange(x[i], [&](int b, int e, const dvec&) { untrimmed += std::size_t(e - b); });
            std::sort(found.begin(), found.end());
            for (std::size_t k = 1; k < found.size(); ++k) twice += found[k] == found[k - 1];
            std::vector<int> diff;
            std::set_difference(brute.begin(), brute.end(), found.begin(), found.end(), std::back_inserter(diff));
            missed += diff.size();
            diff.clear();
            std::set_difference(found.begin(), found.end(), brute.begin(), brute.end(), std::back_inserter(diff));
            extra += diff.size();
        }
        EXPECT_EQ(missed, 0u) << "dimension " << c.dim << ", reach " << c.reach;
        EXPECT_EQ(extra, 0u) << "dimension " << c.dim << ", reach " << c.reach;
        EXPECT_EQ(twice, 0u) << "dimension " << c.dim << ", reach " << c.reach;
        EXPECT_LT(trimmed, untrimmed) << "dimension " << c.dim << ", reach " << c.reach;
        std::cout << "    dimension " << c.dim << ", reach " << c.reach << ": candidates trimmed/full "
                  << double(trimmed) / double(untrimmed) << std::endl;
    }
}

// RowCursor (the CUDA pair loop's visit: forEachTrimmedRow resumable and in
// float) on the same grids, plus shells of points at R (1 - 1e-6) around some
// queries: every brute-force neighbour within R is visited once, in
// forEachTrimmedRow's order, and the float pair vector it rebuilds from
// cell-relative positions and its row offsets is the minimum image to float
// rounding (far from the origin too). A radius 1 % short fails it (checked);
// that the 1e-5 margin covers the float rounding is the argument in
// RowCursor.H: random points do not sample that last ulp.
TEST(NeighbourSearch, rowCursorIsExactInFloat)
{
    const double R = 0.1;
    std::mt19937 gen(5);
    for (const TrimCase& c : trimCases)
    {
        const CellGrid g(c.lo, c.hi, R / c.reach, c.dim, c.periodic);
        const RowGrid rows(g);
        std::vector<dvec> x = randomPoints(c, g, gen, 2500);
        // Around the first 100 points a shell of 40 at R (1 - 1e-6): a visit
        // that trims a hair too tight misses them.
        std::normal_distribution<double> n01;
        for (int i = 0; i < 100; ++i)
            for (int k = 0; k < 40; ++k)
            {
                dvec d(n01(gen), c.dim == 3 ? n01(gen) : 0.0, n01(gen));
                d = d * (R * (1 - 1e-6) / std::sqrt(magSqr(d)));
                dvec p = x[std::size_t(i)] + d;
                g.wrap(p);
                x.push_back(p);
            }
        CellList cl;
        cl.build(x, g);
        // Cell-relative positions as the CUDA back end packs them (cellRelative).
        std::vector<std::array<real, 3>> rel(x.size());
        std::vector<int> cx(x.size());
        for (std::size_t j = 0; j < x.size(); ++j)
        {
            int cj[3];
            g.cellCoords(x[j], cj);
            for (int a = 0; a < 3; ++a) rel[j][std::size_t(a)] = real(x[j][a] - (g.lo_[a] + cj[a] * g.cs_[a]));
            cx[j] = cj[0];
        }
        std::size_t missed = 0, extra = 0, orderDiffers = 0, neighbours = 0;
        double worst = 0;
        for (std::size_t i = 0; i < 2500; i += (i < 100 ? 1 : 5))
        {
            int ci[3];
            g.cellCoords(x[i], ci);
            double l[3];
            float lf[3];
            for (int a = 0; a < 3; ++a)
            {
                l[a] = x[i][a] - (g.lo_[a] + ci[a] * g.cs_[a]);
                lf[a] = float(rel[i][std::size_t(a)]);
            }
            std::vector<int> reference;   // forEachTrimmedRow's neighbours, in its order
            forEachTrimmedRow(g, cl.cellStart().data(), ci, l, R * (1 + 1e-6), c.reach, [&](const NeighbourRow& row) {
                for (int m = row.begin; m < row.end; ++m)
                {
                    const int j = cl.sorted()[m];
                    if (j != int(i) && magSqr(g.minimumImage(x[i] - x[j])) < R * R) reference.push_back(j);
                }
            });
            std::vector<int> found;
            RowCursor cur;
            for (bool more = cur.start(rows, cl.cellStart().data(), ci, lf, float(R * (1 + RowCursor::radiusMargin)),
                                       c.reach);
                 more; more = cur.next(rows, cl.cellStart().data()))
                for (int m = cur.m; m < cur.end; ++m)
                {
                    const int j = cl.sorted()[m];
                    const dvec d = g.minimumImage(x[i] - x[j]);
                    if (j == int(i) || magSqr(d) >= R * R) continue;
                    found.push_back(j);
                    struct P { real x, y, z; };
                    const P A{rel[i][0], rel[i][1], rel[i][2]}, B{rel[std::size_t(j)][0], rel[std::size_t(j)][1], rel[std::size_t(j)][2]};
                    const rvec r = cur.off.pairVector(A, B, cx[std::size_t(j)]);
                    worst = std::max(worst, std::sqrt(magSqr(dvec(r) - d)) / R);
                }
            orderDiffers += found != reference;
            neighbours += reference.size();
            std::vector<int> a = reference, b = found, diff;
            std::sort(a.begin(), a.end());
            std::sort(b.begin(), b.end());
            std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
            missed += diff.size();
            diff.clear();
            std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(diff));
            extra += diff.size();
        }
        EXPECT_EQ(missed, 0u) << "dimension " << c.dim << ", reach " << c.reach << ", x from " << c.lo.x;
        EXPECT_EQ(extra, 0u) << "dimension " << c.dim << ", reach " << c.reach << ", x from " << c.lo.x;
        EXPECT_EQ(orderDiffers, 0u) << "dimension " << c.dim << ", reach " << c.reach << ", x from " << c.lo.x;
        // Float rounding of cell-relative positions (~1e-8 m here) and offsets, not a shift.
        EXPECT_LT(worst, 1e-5) << "dimension " << c.dim << ", reach " << c.reach << ", x from " << c.lo.x;
        EXPECT_GT(neighbours, 1000u);
        std::cout << "    dimension " << c.dim << ", reach " << c.reach << ", x from " << c.lo.x << ": " << neighbours
                  << " neighbours, worst pair vector error " << worst << " R" << std::endl;
    }
}
