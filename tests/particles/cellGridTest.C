// CellGrid: cell counts, errors, wrap, particles leaving the box; a timing.
#include "CellList.H"
#include "ParticleSet.H"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

using namespace sphFoam;

TEST(CellGrid, cellCounts)
{
    const CellGrid g(dvec(0, -5, 0), dvec(2, 5, 1), 0.3, 2, {true, false, false});
    EXPECT_EQ(g.nCells(0), 6);            // floor(2/0.3)
    EXPECT_NEAR(g.cellSize(0), 2.0/6, 1e-15);
    EXPECT_EQ(g.nCells(1), 1);            // 2-D: one cell along y
    EXPECT_EQ(g.nCells(2), 3);
    EXPECT_GE(g.cellSize(2), 0.3);
    EXPECT_EQ(g.nCells(), 18);

    // Exactly 3 cells along a periodic axis are allowed.
    const CellGrid g3(dvec(0, 0, 0), dvec(0.75, 0.75, 0.75), 0.25, 3, {true, true, true});
    EXPECT_EQ(g3.nCells(), 27);

    // Round-off in L/radius never gives a cell below the radius.
    for (double r : {0.1, 0.3, 0.7, 1.1, 0.03})
    {
        for (double L : {0.9, 2.1, 3.3, 1.0, 7.7})
        {
            if (L < 3*r) continue;
            const CellGrid gp(dvec(0, 0, 0), dvec(L, 0, 1), r, 2, {true, false, false});
            EXPECT_GE(gp.cellSize(0), r) << L << " " << r;
        }
    }
    // L = 37*0.03 rounds so that L/37 < 0.03 while floor(L/0.03) = 37: 36 cells.
    const double r = 0.03, L = 37*r;
    const CellGrid gr(dvec(0, 0, 0), dvec(L, 0, 1), r, 2, {true, false, false});
    EXPECT_EQ(gr.nCells(0), 36);
    EXPECT_GE(gr.cellSize(0), r);
}

TEST(CellGrid, errors)
{
    // Fewer than 3 cells along a periodic axis.
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(0.5, 0, 1), 0.25, 2, {true, false, false}), FatalError);
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(0.74, 1, 1), 0.25, 3, {true, false, false}), FatalError);
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(1, 0.74, 1), 0.25, 3, {false, true, false}), FatalError);
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(1, 1, 0.5), 0.25, 3, {false, false, true}), FatalError);
    try
    {
        CellGrid(dvec(0, 0, 0), dvec(0.5, 0, 1), 0.25, 2, {true, false, false});
        FAIL();
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("at least 3"), std::string::npos) << e.what();
    }

    // Non-positive or non-finite radius.
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(1, 0, 1), 0.0, 2), FatalError);
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(1, 0, 1), -0.1, 2), FatalError);
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(1, 0, 1), std::nan(""), 2), FatalError);

    // Bad dimension, periodic y in 2-D, inverted box, too many cells.
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(1, 1, 1), 0.1, 1), FatalError);
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(1, 1, 1), 0.1, 2, {false, true, false}), FatalError);
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(-1, 0, 1), 0.1, 2), FatalError);
    EXPECT_THROW(CellGrid(dvec(0, 0, 0), dvec(1e4, 1e4, 1e4), 1e-3, 3), FatalError);

    // A non-periodic axis shorter than the radius is one cell, not an error.
    EXPECT_NO_THROW(CellGrid(dvec(0, 0, 0), dvec(1, 0, 0.05), 0.1, 2));
}

TEST(CellGrid, wrapAt2kmKeepsDoublePrecision)
{
    const double dx = 0.01;
    const CellGrid g(dvec(0, 0, 0), dvec(2000, 0, 1), 3*dx, 2, {true, false, false});
    for (double x0 : {1999.995, 1999.9999, 0.003, 1000.0, 1234.5678})
    {
        dvec x(x0, 0, 0.5);
        // Past the upper face and back through the lower face.
        const double step = x0 > 1000 ? 0.01 : -0.01;
        x.x += step;
        g.wrap(x);
        EXPECT_GE(x.x, 0.0);
        EXPECT_LE(x.x, 2000.0);
        x.x -= step;
        g.wrap(x);
        EXPECT_NEAR(x.x, x0, 1e-6*dx) << x0;
        EXPECT_EQ(x.z, 0.5);

        // A whole period out and back.
        dvec y(x0 + 2000.0, 0, 0);
        g.wrap(y);
        EXPECT_NEAR(y.x, x0, 1e-6*dx);
        y.x -= 2000.0;
        g.wrap(y);
        EXPECT_NEAR(y.x, x0, 1e-6*dx);
    }

    // Many small steps across the seam, forward and back: the position returns.
    dvec x(1999.99, 0, 0);
    for (int k = 0; k < 1000; ++k) { x.x += 0.0007; g.wrap(x); }
    for (int k = 0; k < 1000; ++k) { x.x -= 0.0007; g.wrap(x); }
    EXPECT_NEAR(x.x, 1999.99, 1e-6*dx);

    // The resolution float would give there is too coarse: positions must be double.
    const float xf = 1999.995f;
    EXPECT_GT(std::abs(double(xf) - 1999.995), 1e-6*dx);

    // wrap over a vector; wrapped positions map into the grid.
    std::vector<dvec> v{dvec(-0.001, 0, 0.2), dvec(2000.002, 0, 0.3), dvec(5, 0, 0.4)};
    g.wrap(v);
    EXPECT_NEAR(v[0].x, 1999.999, 1e-9);
    EXPECT_NEAR(v[1].x, 0.002, 1e-9);
    EXPECT_EQ(v[2].x, 5.0);
    EXPECT_EQ(g.axisCell(v[0].x, 0), g.nCells(0) - 1);
    EXPECT_EQ(g.axisCell(v[1].x, 0), 0);
}

TEST(CellGrid, countOutside)
{
    const CellGrid g(dvec(0, 0, 0), dvec(10, 0, 2), 0.1, 2, {true, false, false});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<dvec> x{
        dvec(5, 0, 1),        // inside
        dvec(5, 7, 1),        // y ignored in 2-D
        dvec(5, 0, -0.01),    // below the bed
        dvec(5, 0, 2.5),      // above the top
        dvec(10.5, 0, 1),     // along the periodic axis: not counted (wrap first)
        dvec(5, 0, nan),      // blown up
        dvec(0, 0, 0),        // on the faces: inside
        dvec(10, 0, 2),
    };
    EXPECT_EQ(g.countOutside(x), 3u);
    EXPECT_TRUE(g.outside(x[5]));
    EXPECT_FALSE(g.outside(x[6]));
    // Outside particles are clamped into the edge cells, NaN into cell 0.
    EXPECT_EQ(g.axisCell(-0.01, 2), 0);
    EXPECT_EQ(g.axisCell(2.5, 2), g.nCells(2) - 1);
    EXPECT_EQ(g.axisCell(nan, 2), 0);
    EXPECT_EQ(g.axisCell(1e300, 2), g.nCells(2) - 1);
    EXPECT_EQ(g.axisCell(-1e300, 2), 0);

    const CellGrid g3(dvec(0, 0, 0), dvec(1, 1, 1), 0.1, 3);
    EXPECT_EQ(g3.countOutside({dvec(0.5, 1.1, 0.5), dvec(0.5, 0.5, 0.5)}), 1u);
}

// Cost of the build and of a neighbour sweep (printed, not asserted): a 2-D
// lattice, support 3 dx (Gaussian h = dx).
TEST(CellListTiming, lattice2D)
{
    const double dx = 0.01;
    const int nx = 2000, nz = 100;   // 20 m x 1 m, 200k particles
    const CellGrid g(dvec(0, 0, 0), dvec(nx*dx, 0, nz*dx*1.5), 3*dx, 2, {true, false, false});
    ParticleSet s("fluid");
    s.reserve(std::size_t(nx)*nz);
    // Column-major generation order (not cell order), as a generator might.
    for (int i = 0; i < nx; ++i)
        for (int k = 0; k < nz; ++k)
            s.push_back(dvec((i + 0.5)*dx, 0, (k + 0.5)*dx), rvec(), real(1000), real(0), real(0.1),
                        ParticleSet::fluidPatch, std::int64_t(i)*nz + k);

    using clk = std::chrono::steady_clock;
    auto ms = [](clk::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
    CellList cl;
    cl.build(s.x, g);
    const auto t0 = clk::now();
    const int reps = 5;
    for (int r = 0; r < reps; ++r) cl.build(s.x, g);
    const auto t1 = clk::now();
    const std::size_t pairsUnsorted = cl.countPairs(s.x, s.x, 3*dx, true);
    const auto t2 = clk::now();
    const std::vector<int> order = cl.order();
    s.applyPermutation(order);   // first call: allocates the scratch buffers
    const auto t2b = clk::now();
    ParticleSet again = s;
    const auto t2c = clk::now();
    again.applyPermutation(order);
    again.applyPermutation(order);
    const auto t2d = clk::now();
    cl.afterApplyPermutation();
    const auto t3 = clk::now();
    const std::size_t pairsSorted = cl.countPairs(s.x, s.x, 3*dx, true);
    const auto t4 = clk::now();
    const std::size_t candidates = cl.countCandidates(s.x);

    EXPECT_EQ(pairsSorted, pairsUnsorted);
    EXPECT_TRUE(cl.inCellOrder());
    (void)t3;
    const double n = double(s.size());
    std::printf("[timing] %zu particles: build %.2f ms (%.1f ns/particle); permute %.2f ms (first), %.2f ms (again);\n"
                "[timing] pair sweep unsorted %.2f ms, sorted %.2f ms (%.1f ns/particle, %.2f ns/candidate);\n"
                "[timing] %.1f neighbours, %.1f candidates per particle\n",
                s.size(), ms(t1 - t0)/reps, 1e6*ms(t1 - t0)/reps/n, ms(t2b - t2), ms(t2d - t2c)/2,
                ms(t2 - t1), ms(t4 - t3), 1e6*ms(t4 - t3)/n, 1e6*ms(t4 - t3)/double(candidates),
                double(pairsSorted)/n, double(candidates)/n);
}
