// The wall shear of a synthetic 3-D channel (WallShear.H): a bed (patch 0) and
// two side walls (patch 1) of boundary particles, periodic along x, and a
// lattice of fluid inside. Per patch the friction force must be the formula
//   F_p = -sum_i m_i (C_rough,p/dx) |v_i| v_i / L    (drag_p = sum m (C/dx) |v| v_x / L)
// over the particles within the patch's range of one of its particles (found
// here by brute force, periodic images included), each patch's perimeter
// bins must add up to its drag, and the bed's share be drag_bed / the total.
#include "WallShear.H"
#include "WallShearChannel.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphFoam;

namespace
{
using namespace test::wallShearChannel;

SceneParameters scene(double CroughBed, double CroughWalls, const std::string& range)
{
    SceneParameters s;
    s.dimension = 3;
    s.dx = dx;
    s.dxc = dxc;
    s.lower = dvec(0, -0.2, -0.2);
    s.upper = dvec(L, B + 0.2, 2 * H + 0.1);
    s.periodic = {true, false, false};
    s.g = dvec(0.0981, 0, -9.81);
    for (const auto& [name, C] : {std::pair<std::string, double>{"bed", CroughBed}, {"walls", CroughWalls}})
    {
        BoundaryPatch p;
        p.name = name;
        p.r0 = dx;
        p.friction = true;
        p.Crough = C;
        p.frictionRange = range;
        s.patches.push_back(p);
        s.patchNames.push_back(name);
    }
    return s;
}

//- The fluid lattice with masses that vary (so that m_i counts).
ParticleSet fluid(double jitter = 0.5) { return test::wallShearChannel::fluid(jitter, true); }

//- The formula, by brute force over the boundary particles.
std::vector<dvec> expectedForce(const SceneParameters& s, const ParticleSet& f, const ParticleSet& w)
{
    std::vector<dvec> F(2, dvec(0, 0, 0));
    for (std::size_t i = 0; i < f.size(); ++i)
        for (int p = 0; p < 2; ++p)
        {
            const double range = s.patches[std::size_t(p)].frictionRange == "kernel" ? s.support() : dx;
            bool touches = false;
            for (std::size_t j = 0; j < w.size() && !touches; ++j)
                for (const double shift : {-L, 0.0, L})
                {
                    if (w.patch[j] != p) continue;
                    const dvec r = f.x[i] - (w.x[j] + dvec(shift, 0, 0));
                    touches = touches || magSqr(r) < range * range;
                }
            if (!touches) continue;
            const dvec v(f.U[i]);
            const double speed = std::sqrt(magSqr(v));
            F[std::size_t(p)] += (-double(f.mass[i]) * s.patches[std::size_t(p)].Crough / dx * speed / L) * v;
        }
    return F;
}

void expectFormula(const SceneParameters& s, double jitter)
{
    const ParticleSet w = walls(), f = fluid(jitter);
    const WallShearResult r = WallShear(s, w).evaluate(f, L);
    const std::vector<dvec> F = expectedForce(s, f, w);
    ASSERT_EQ(r.patches.size(), 2u);
    double drag = 0;
    for (int p = 0; p < 2; ++p)
    {
        const PatchShear& ps = r.patches[std::size_t(p)];
        // The friction constants are floats (real): C/dx and |v| v to ~1e-7.
        EXPECT_NEAR(ps.force.x, F[std::size_t(p)].x, 1e-6 * std::abs(F[std::size_t(p)].x)) << ps.name;
        EXPECT_NEAR(ps.force.y, F[std::size_t(p)].y, 1e-6 * std::abs(F[std::size_t(p)].x)) << ps.name;
        EXPECT_NEAR(ps.force.z, F[std::size_t(p)].z, 1e-6 * std::abs(F[std::size_t(p)].x)) << ps.name;
        EXPECT_NEAR(ps.drag, -F[std::size_t(p)].x, 1e-6 * std::abs(F[std::size_t(p)].x));
        double bins = 0;
        for (const ShearBin& bin : ps.bins) bins += bin.tau * dx;
        EXPECT_NEAR(bins, ps.drag, 1e-9 * ps.drag) << ps.name;
        drag -= F[std::size_t(p)].x;
    }
    EXPECT_NEAR(r.drag, drag, 1e-6 * drag);
    EXPECT_NEAR(r.bedShare, -F[0].x / drag, 1e-6);
}
} // namespace

TEST(WallShear, frictionForcePerPatchIsTheFormulaWithinTheLennardJonesRange)
{
    const SceneParameters s = scene(0.03, 0.006, "lennardJones");
    expectFormula(s, 0.5);
    expectFormula(s, 0);
    // On the lattice, within r0 = dx: the first layer above the bed (10 x 12
    // particles) and the first column beside each wall (2 x 12 x 6); the
    // corners feel both.
    const WallShearResult r = WallShear(s, walls()).evaluate(fluid(0), L);
    EXPECT_NEAR(r.patches[0].particles, 120, 1e-12);
    EXPECT_NEAR(r.patches[1].particles, 144, 1e-12);
    // The bed's bins lie along y, one a column, across the axis; a wall's up z,
    // one a layer, at its first column, each wall on its side.
    ASSERT_EQ(r.patches[0].bins.size(), 10u);
    for (const ShearBin& bin : r.patches[0].bins)
    {
        EXPECT_NEAR(bin.z, 0.5 * dx, 1e-12);
        EXPECT_EQ(bin.side, 0);
    }
    EXPECT_NEAR(r.patches[0].bins[0].y, 0.5 * dx, 1e-12);
    EXPECT_NEAR(r.patches[0].bins[9].y, B - 0.5 * dx, 1e-12);
    EXPECT_NEAR(r.patches[0].perimeter, B, 1e-12);   // the bed's ten columns of dx
    ASSERT_EQ(r.patches[1].bins.size(), 12u);
    EXPECT_NEAR(r.patches[1].perimeter, 2 * 6 * dx, 1e-12);   // both walls up to the sixth layer
    for (const ShearBin& bin : r.patches[1].bins)
    {
        EXPECT_NEAR(bin.side == 0 ? bin.y : B - bin.y, 0.5 * dx, 1e-12);
        EXPECT_NEAR(bin.particles, 12, 1e-12);
    }
}

TEST(WallShear, frictionForcePerPatchIsTheFormulaWithinTheKernelRange)
{
    expectFormula(scene(0.01, 0.02, "kernel"), 0.5);
}

// The weight along the flow per unit length, against which the drag balances.
TEST(WallShear, weightAlongTheFlow)
{
    const SceneParameters s = scene(0.03, 0.006, "lennardJones");
    const ParticleSet f = fluid();
    double m = 0;
    for (const real mi : f.mass) m += double(mi);
    const WallShearResult r = WallShear(s, walls()).evaluate(f, L);
    EXPECT_NEAR(r.weight, m * 0.0981 / L, 1e-9 * r.weight);
    EXPECT_NEAR(r.balance, r.drag / r.weight, 1e-12);
}
