// The half-stencil visit (HalfStencil.H) against brute force: over all sorted
// positions k, every unordered pair within the radius exactly once, with the
// minimum-image shift, on the random configurations of the gather tests.
#include "CellList.H"
#include "HalfStencil.H"
#include "NeighbourCases.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <vector>

using namespace sphFoam;
using namespace neighbourCases;

namespace
{
//- An unordered pair (i < j) and the shift s with x_i - (x_j + s) the pair vector.
struct FoundPair
{
    int i, j;
    dvec shift;
};

void checkHalfStencil(const Case& c, const CellGrid& grid, const std::vector<dvec>& x)
{
    CellList cl;
    cl.build(x, grid);
    const int n = cl.size();
    const int* sorted = cl.sorted().data();
    const double r2 = c.radius*c.radius;

    std::vector<FoundPair> found;
    std::size_t candidates = 0, duplicates = 0;
    for (int k = 0; k < n; ++k)
    {
        const int i = sorted[k];
        std::vector<int> visited;
        forEachHalfNeighbourRange(grid, cl.cellStart().data(), x[i], k, [&](int begin, int end, const dvec& shift)
        {
            ASSERT_LT(begin, end);
            ASSERT_GE(begin, 0);
            ASSERT_LE(end, n);
            for (int m = begin; m < end; ++m)
            {
                const int j = sorted[m];
                visited.push_back(j);
                if (magSqr(x[i] - (x[j] + shift)) < r2)
                {
                    if (i < j) found.push_back({i, j, shift});
                    else found.push_back({j, i, -shift});
                }
            }
        });
        candidates += visited.size();
        std::sort(visited.begin(), visited.end());
        duplicates += visited.end() - std::unique(visited.begin(), visited.end());
        EXPECT_FALSE(std::binary_search(visited.begin(), visited.end(), i)) << "the particle itself, i = " << i;
    }
    EXPECT_EQ(duplicates, 0u) << "a candidate was visited twice from one particle";

    // Each candidate relation {i, j} of the full (symmetric) stencil once: the
    // full visit counts n self-visits and every pair twice.
    const std::size_t full = cl.countCandidates(x);
    EXPECT_EQ(2*candidates + std::size_t(n), full);

    std::sort(found.begin(), found.end(),
              [](const FoundPair& a, const FoundPair& b) { return std::tie(a.i, a.j) < std::tie(b.i, b.j); });
    std::vector<dvec> bruteShift;
    const PairSet all = brutePairs(c, x, x, true, &bruteShift);
    PairSet expected;
    std::vector<dvec> expectedShift;
    for (std::size_t p = 0; p < all.size(); ++p)
    {
        if (all[p].first < all[p].second)
        {
            expected.push_back(all[p]);
            expectedShift.push_back(bruteShift[p]);
        }
    }
    ASSERT_GT(expected.size(), 0u);
    ASSERT_EQ(found.size(), expected.size()) << "pairs within the radius (each once)";
    int shown = 0;
    for (std::size_t p = 0; p < found.size(); ++p)
    {
        const std::pair<int, int> f(found[p].i, found[p].j);
        if (f != expected[p])
        {
            if (shown++ < 5)
                ADD_FAILURE() << "pair " << p << ": found (" << f.first << "," << f.second << ") expected ("
                              << expected[p].first << "," << expected[p].second << ")";
            continue;
        }
        EXPECT_EQ(magSqr(found[p].shift - expectedShift[p]), 0.0) << "shift of pair (" << f.first << "," << f.second << ")";
    }
}
} // namespace

class HalfStencil : public ::testing::TestWithParam<Case> {};

TEST_P(HalfStencil, everyPairOnce)
{
    for (unsigned seed : {1u, 7u, 42u, 2024u})
    {
        const Case& c = GetParam();
        SCOPED_TRACE(c.name + ", seed " + std::to_string(seed));
        std::mt19937 rng(seed);
        const CellGrid grid(c.lower, c.upper, c.radius, c.dimension, c.periodic);
        std::vector<dvec> x = randomPositions(c, c.n, rng);
        {
            SCOPED_TRACE("unsorted");
            checkHalfStencil(c, grid, x);
        }
        CellList cl;
        cl.build(x, grid);
        std::vector<dvec> y(x.size());
        for (std::size_t k = 0; k < y.size(); ++k) y[k] = x[cl.order()[k]];
        SCOPED_TRACE("in cell order");
        checkHalfStencil(c, grid, y);
    }
}

INSTANTIATE_TEST_SUITE_P(Particles, HalfStencil, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// Crowded at both ends of a 2 km period (most pairs across the seam), and a
// 3-D box of one cell along y.
TEST(HalfStencil, seamAndThinBox)
{
    const Case seam{"seam", dvec(0, 0, 0), dvec(2000, 0, 0.2), 0.03, 2, {true, false, false}, 1500};
    const Case thin{"thinY", dvec(0, 0, 0), dvec(1, 0.1, 0.6), 0.15, 3, {true, false, true}, 1200};
    for (const Case* pc : {&seam, &thin})
    {
        const Case& c = *pc;
        SCOPED_TRACE(c.name);
        const CellGrid grid(c.lower, c.upper, c.radius, c.dimension, c.periodic);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<dvec> x = randomPositions(c, c.n, rng);
        if (&c == &seam)
            for (dvec& xi : x) xi.x = u(rng) < 0.5 ? 0.15*u(rng) : 2000 - 0.15*u(rng);
        if (&c == &thin) EXPECT_EQ(grid.nCells(1), 1);
        checkHalfStencil(c, grid, x);
    }
}
