// ParticleSet storage and re-sorting by cell.
#include "CellList.H"
#include "ParticleSet.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace sphFoam;

namespace
{
// Fields derived from the id, so that a mixed-up permutation shows.
Particle makeParticle(std::int64_t id, const dvec& x)
{
    Particle q;
    q.x = x;
    q.U = rvec(real(id), real(2*id), real(-id));
    q.rho = real(1000 + id);
    q.p = real(3*id);
    q.mass = real(0.5*double(id));
    q.patch = int(id % 5) - 1;
    q.id = id;
    return q;
}

void expectFieldsTogether(const ParticleSet& s, const std::vector<dvec>& xOfId)
{
    ASSERT_TRUE(s.consistent());
    for (std::size_t k = 0; k < s.size(); ++k)
    {
        const std::int64_t id = s.id[k];
        const Particle q = makeParticle(id, xOfId[id]);
        EXPECT_EQ(s.x[k].x, q.x.x);
        EXPECT_EQ(s.x[k].z, q.x.z);
        EXPECT_EQ(s.U[k].x, q.U.x);
        EXPECT_EQ(s.U[k].y, q.U.y);
        EXPECT_EQ(s.U[k].z, q.U.z);
        EXPECT_EQ(s.rho[k], q.rho);
        EXPECT_EQ(s.p[k], q.p);
        EXPECT_EQ(s.mass[k], q.mass);
        EXPECT_EQ(s.patch[k], q.patch);
    }
}
} // namespace

TEST(ParticleSet, pushBackResizeAccess)
{
    ParticleSet s("fluid");
    EXPECT_TRUE(s.empty());
    s.push_back(dvec(1, 0, 2), rvec(3, 0, 4), real(1000), real(5), real(0.01), ParticleSet::fluidPatch, 17);
    s.push_back(makeParticle(4, dvec(0.5, 0, 0.25)));
    ASSERT_EQ(s.size(), 2u);
    EXPECT_TRUE(s.consistent());
    EXPECT_EQ(s.patch[0], -1);
    EXPECT_EQ(s.id[0], 17);
    const Particle q = s.particle(1);
    EXPECT_EQ(q.id, 4);
    EXPECT_EQ(q.rho, real(1004));
    s.resize(5);
    EXPECT_TRUE(s.consistent());
    EXPECT_EQ(s.patch[4], ParticleSet::fluidPatch);
    EXPECT_EQ(s.rho[4], real(0));
    s.set(4, makeParticle(9, dvec(1, 0, 1)));
    EXPECT_EQ(s.id[4], 9);
    s.clear();
    EXPECT_TRUE(s.empty());
    EXPECT_TRUE(s.consistent());
}

TEST(ParticleSet, applyPermutationKeepsFieldsTogether)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 3000;
    std::vector<dvec> xOfId(n);
    ParticleSet s("fluid");
    for (int i = 0; i < n; ++i)
    {
        xOfId[i] = dvec(4*u(rng), 0, u(rng));
        s.push_back(makeParticle(i, xOfId[i]));
    }

    // A random permutation.
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    ASSERT_TRUE(ParticleSet::isPermutation(order, n));
    s.applyPermutation(order);
    for (int k = 0; k < n; ++k)
    {
        EXPECT_EQ(s.id[k], order[k]);
    }
    expectFieldsTogether(s, xOfId);

    // Sort by cell.
    const CellGrid grid(dvec(0, 0, 0), dvec(4, 0, 1), 0.1, 2, {true, false, false});
    CellList cl;
    cl.build(s.x, grid);
    EXPECT_FALSE(cl.inCellOrder());
    for (int k = 1; k < n; ++k)
    {
        EXPECT_LE(cl.cellOf(cl.sorted()[k - 1]), cl.cellOf(cl.sorted()[k]));
    }
    s.applyPermutation(cl.order());
    expectFieldsTogether(s, xOfId);
    for (int k = 1; k < n; ++k)
    {
        EXPECT_LE(grid.cellIndex(s.x[k - 1]), grid.cellIndex(s.x[k])) << k;
    }

    // The list follows the permutation without a rebuild, and matches a rebuild.
    cl.afterApplyPermutation();
    EXPECT_TRUE(cl.inCellOrder());
    CellList rebuilt;
    rebuilt.build(s.x, grid);
    EXPECT_TRUE(rebuilt.inCellOrder());
    EXPECT_EQ(cl.sorted(), rebuilt.sorted());
    EXPECT_EQ(cl.cellOf(), rebuilt.cellOf());
    EXPECT_EQ(cl.cellStart(), rebuilt.cellStart());
    for (int k = 0; k < n; ++k)
    {
        EXPECT_EQ(rebuilt.sorted()[k], k);   // stable counting sort: identity once sorted
    }
}

TEST(ParticleSet, applyPermutationRejectsBadOrder)
{
    ParticleSet s("fluid");
    for (int i = 0; i < 4; ++i) s.push_back(makeParticle(i, dvec(i, 0, 0)));
    EXPECT_THROW(s.applyPermutation({0, 1, 2}), FatalError);
    EXPECT_THROW(s.applyPermutation({0, 1, 2, 4}), FatalError);
    EXPECT_THROW(s.applyPermutation({0, -1, 2, 3}), FatalError);
    EXPECT_FALSE(ParticleSet::isPermutation({0, 1, 1, 3}, 4));
    s.rho.pop_back();
    EXPECT_THROW(s.applyPermutation({0, 1, 2, 3}), FatalError);
}

TEST(CellList, sortedOrderAndReuse)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.2, 1.2);   // some outside the box
    const CellGrid grid(dvec(0, 0, 0), dvec(1, 1, 1), 0.1, 3);
    std::vector<dvec> x(5000);
    for (dvec& xi : x) xi = dvec(u(rng), u(rng), u(rng));

    CellList cl;
    cl.build(x, grid);
    const int* startData = cl.cellStart().data();
    const int* sortedData = cl.sorted().data();
    ASSERT_EQ(cl.size(), int(x.size()));
    ASSERT_EQ(int(cl.cellStart().size()), grid.nCells() + 1);
    for (int c = 0; c < grid.nCells(); ++c)
    {
        for (int k = cl.cellStart()[c]; k < cl.cellStart()[c + 1]; ++k)
        {
            EXPECT_EQ(cl.cellOf(cl.sorted()[k]), c);
            if (k > cl.cellStart()[c]) EXPECT_LT(cl.sorted()[k - 1], cl.sorted()[k]);   // stable
        }
    }
    std::vector<int> s = cl.sorted();
    std::sort(s.begin(), s.end());
    for (int k = 0; k < int(s.size()); ++k) ASSERT_EQ(s[k], k);

    // Rebuild over fewer particles: no reallocation.
    x.resize(4000);
    cl.build(x, grid);
    EXPECT_EQ(cl.cellStart().data(), startData);
    EXPECT_EQ(cl.sorted().data(), sortedData);
    EXPECT_EQ(cl.cellStart().back(), 4000);

    // x-fastest cell order.
    EXPECT_EQ(grid.cellIndex(dvec(0.15, 0.05, 0.05)), 1);
    EXPECT_EQ(grid.cellIndex(dvec(0.05, 0.15, 0.05)), 10);
    EXPECT_EQ(grid.cellIndex(dvec(0.05, 0.05, 0.15)), 100);
}

TEST(CellList, emptySet)
{
    const CellGrid grid(dvec(0, 0, 0), dvec(1, 0, 1), 0.1, 2);
    CellList cl;
    cl.build({}, grid);
    EXPECT_EQ(cl.size(), 0);
    int visited = 0;
    cl.forEachNeighbour(dvec(0.5, 0, 0.5), [&](int, const dvec&) { ++visited; });
    EXPECT_EQ(visited, 0);
}
