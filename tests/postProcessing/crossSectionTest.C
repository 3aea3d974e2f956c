// postProcess -func openChannel in 3-D on synthetic channels whose answer is
// known: a lattice (dx) of a rectangular section carrying
//   u(y, z) = (a ln(z/ks) + b) f(y),   f(y) = 1 - c ((y - yc)/(B/2))^2
// must give back u(y, z) cell by cell, the depth and q across the width, the
// section's H, Rh and n, and the centreline's log law; a trapezoid's lattice its
// depth from the area and h(y) across the width.
#include "OpenChannelAnalysis.H"
#include "SectionHydraulics.H"
#include "logLaw.H"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace sphFoam;

namespace
{
constexpr double a = 0.5, b = 2.0, ks = 0.02, c = 0.3;

struct Lattice
{
    double L = 1, B = 1.2, H = 0.6, dx = 0.05;
    double y0 = 0.3137;   //!< the first wall: off the grid of dx, so the columns' phase must be found
    double yc() const { return y0 + 0.5 * B; }
    double f(double y) const { const double e = (y - yc()) / (0.5 * B); return 1 - c * e * e; }
    double u(double y, double z) const { return (a * std::log(z / ks) + b) * f(y); }
};

//- Particles at (i + 1/2, j + 1/2, k + 1/2) dx inside the section: `inside(y, z)`.
ParticleSet fill(const Lattice& g, double yFrom, double yTo, const std::function<bool(double, double)>& inside,
                 const std::function<double(double, double)>& u)
{
    ParticleSet f("fluid");
    const int nx = int(std::lround(g.L / g.dx)), ny = int(std::lround((yTo - yFrom) / g.dx));
    const int nz = int(std::lround(g.H / g.dx));
    for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k)
        {
            const double y = yFrom + (j + 0.5) * g.dx, z = (k + 0.5) * g.dx;
            if (!inside(y, z)) continue;
            for (int i = 0; i < nx; ++i)
            {
                Particle q;
                q.x = dvec((i + 0.5) * g.dx, y, z);
                q.U = rvec(real(u(y, z)), 0, 0);
                q.rho = 1000;
                q.mass = real(1000 * g.dx * g.dx * g.dx);
                f.push_back(q);
            }
        }
    return f;
}

OpenChannelInputs inputs(const Lattice& g, double m)
{
    OpenChannelInputs in;
    in.length = g.L;
    in.dx = g.dx;
    in.S0 = 0.01;
    in.dimension = 3;
    in.sideWalls = true;
    in.width = g.B;
    in.sideSlope = m;
    return in;
}
} // namespace

TEST(OpenChannelCrossSection, rectangularRecoversTheFieldDepthDischargeAndCentreline)
{
    const Lattice g;
    const ParticleSet f = fill(g, g.y0, g.y0 + g.B, [](double, double) { return true; },
                               [&](double y, double z) { return g.u(y, z); });
    const OpenChannelResult r = analyseOpenChannel(f, inputs(g, 0));

    // Every cell holds one lattice line along x: u and fill exact to float rounding of U.
    ASSERT_EQ(r.cross.cells.size(), 24u * 12u);
    for (const auto& cell : r.cross.cells)
    {
        EXPECT_NEAR(cell.u, g.u(cell.y, cell.z), 1e-6 * g.u(cell.y, cell.z)) << cell.y << " " << cell.z;
        EXPECT_NEAR(cell.fill, 1, 1e-6);
    }
    // Across the width: h = H in every column, q = the column's midpoint sum of u dx.
    ASSERT_EQ(r.cross.width.size(), 24u);
    for (const auto& w : r.cross.width)
    {
        double q = 0;
        for (int k = 0; k < 12; ++k) q += g.u(w.y, (k + 0.5) * g.dx) * g.dx;
        EXPECT_NEAR(w.h, g.H, 1e-6);
        EXPECT_NEAR(w.q, q, 1e-6 * q);
    }
    // The section: H from A = B H, Rh = A/P, q = Q/B, n from V = Q/A (Eq. 11).
    double Q = 0;
    for (std::size_t i = 0; i < f.size(); ++i) Q += double(f.U[i].x) * g.dx * g.dx * g.dx / g.L;
    EXPECT_NEAR(r.H, g.H, 1e-6);
    EXPECT_NEAR(r.Rh, g.B * g.H / (g.B + 2 * g.H), 1e-6);
    EXPECT_NEAR(r.cross.Q, Q, 1e-6 * Q);
    EXPECT_NEAR(r.q, Q / g.B, 1e-6 * Q);
    EXPECT_NEAR(r.n, std::pow(r.Rh, 2.0 / 3.0) * 0.1 / (Q / (g.B * g.H)), 1e-6 * r.n);
    EXPECT_NEAR(r.cross.yCentre, g.yc(), 1e-9);

    // The centreline: 24 columns, the axis between the middle two, dx/2 off it,
    // where f = 1 - c (dx/B)^2: the fit's slope is a f there (the whole
    // section's profile would give a mean(f) = 0.9 a).
    const double fc = g.f(g.yc() + 0.5 * g.dx);
    EXPECT_NEAR(r.a, a * fc, 1e-5);
    // Its log-law RMS is the centreline's against Eq. 12 with the section's v* and ks.
    double dev2 = 0;
    int n = 0;
    for (const auto& p : r.profile)
        if (p.z >= r.zFitFrom && p.z <= 0.9 * r.H)
        {
            const double d = (g.u(g.yc() + 0.5 * g.dx, p.z) - openChannel::logLawVelocity(p.z, r.vstar, r.ks)) / r.V;
            dev2 += d * d;
            ++n;
        }
    ASSERT_GT(n, 5);
    EXPECT_NEAR(r.logLawRmsDeviation, std::sqrt(dev2 / n), 1e-6);
}

TEST(OpenChannelCrossSection, trapezoidDepthFromTheAreaAndAcrossTheWidth)
{
    // B = 1, m = 1.5: the lattice points inside |y - yc| < B/2 + m z, z < H.
    Lattice g;
    g.B = 1;
    g.H = 0.5;
    const double m = 1.5, top = g.B + 2 * m * g.H;
    const auto inside = [&](double y, double z) { return std::abs(y - g.yc()) < 0.5 * g.B + m * z; };
    const ParticleSet f = fill(g, g.yc() - 0.5 * top, g.yc() + 0.5 * top, inside, [](double, double) { return 2.0; });
    const OpenChannelResult r = analyseOpenChannel(f, inputs(g, m));

    // H is the depth at which the section holds the particles' area (Eq. H5).
    const double A = double(f.size()) * g.dx * g.dx / std::round(g.L / g.dx);
    EXPECT_NEAR((g.B + m * r.H) * r.H, A, 1e-9);
    EXPECT_NEAR(r.cross.A, A, 1e-9);
    // The staircase of a lattice: the depth within a layer of the section's.
    EXPECT_NEAR(r.H, g.H, g.dx);
    EXPECT_NEAR(r.cross.P, g.B + 2 * r.H * std::sqrt(1 + m * m), 1e-12);
    EXPECT_NEAR(r.V, 2.0, 1e-6);
    EXPECT_NEAR(r.q, 2.0 * A / g.B, 1e-6);
    // h(y): H on the bed, H - (|y - yc| - B/2)/m over the banks, to a layer.
    ASSERT_FALSE(r.cross.width.empty());
    for (const auto& w : r.cross.width)
    {
        const double h = std::min(g.H, g.H - (std::abs(w.y - g.yc()) - 0.5 * g.B) / m);
        EXPECT_NEAR(w.h, h, g.dx) << "y " << w.y;
        EXPECT_NEAR(w.q, 2.0 * w.h, 1e-5);
    }
    // The section's depth formula is the root of (B + m H) H = A.
    EXPECT_NEAR(sectionDepth((1 + 1.5 * 0.4) * 0.4, 1, 1.5), 0.4, 1e-12);
    EXPECT_NEAR(sectionDepth(0.8, 2, 0), 0.4, 1e-12);
}

// Periodic across y (no side walls): the 2-D formulas with B the period, and
// the cross-section still measured.
TEST(OpenChannelCrossSection, wideChannelKeepsTheTwoDimensionalHydraulics)
{
    const Lattice g;
    const ParticleSet f = fill(g, g.y0, g.y0 + g.B, [](double, double) { return true; },
                               [&](double, double z) { return a * std::log(z / ks) + b; });
    OpenChannelInputs in = inputs(g, 0);
    in.sideWalls = false;
    const OpenChannelResult r = analyseOpenChannel(f, in);
    EXPECT_NEAR(r.H, g.H, 1e-6);
    EXPECT_NEAR(r.Rh, r.H, 1e-12);
    EXPECT_NEAR(r.a, a, 1e-4);
    EXPECT_EQ(r.cross.width.size(), 24u);
    EXPECT_NEAR(r.cross.B, g.B, 1e-12);
}
