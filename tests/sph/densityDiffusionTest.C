// Density diffusion terms: Molteni & Colagrossi (2009) and Fourtakas et al. (2019).
#include "sph/densityDiffusion/DensityDiffusion.H"
#include "sph/kernels/Gaussian.H"
#include "sph/kernels/WendlandC2.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphFoam;

namespace
{
const double h = 0.05, cs = 20, rho0 = 1000, delta = 0.1, mB = 0.0025;
const dvec g(0, 0, -9.81);

struct Pair
{
    rvec r;
    real r2, F;
};

template<class K>
Pair pairAt(const K& k, double x, double y, double z)
{
    Pair p;
    p.r = rvec(real(x), real(y), real(z));
    p.r2 = magSqr(p.r);
    p.F = k.gradFactor(p.r2);
    return p;
}
} // namespace

TEST(DensityDiffusion, molteniColagrossiZeroForEqualDensities)
{
    const GaussianKernel<2> k(h);
    const DensityDiffusionMolteniColagrossi2009 mc(delta, h, cs);
    for (double rho : {990.0, 1000.0, 1012.5})
        for (double d : {0.2, 1.0, 2.5})
        {
            const Pair p = pairAt(k, 0.6 * d * h, 0, -0.8 * d * h);
            EXPECT_EQ(mc.rate(real(rho), real(rho), real(mB), p.r, p.r2, p.F), real(0));
        }
}

// Drives differences down: rho_A > rho_B gives d rho_A/dt < 0, and the reverse
// pair gives the partner a gain; the rate is linear in the difference.
TEST(DensityDiffusion, molteniColagrossiSmooths)
{
    const WendlandC2Kernel<3> k(h);
    const DensityDiffusionMolteniColagrossi2009 mc(delta, h, cs);
    for (double d : {0.1, 0.7, 1.5, 1.95})
    {
        const Pair p = pairAt(k, 0.48 * d * h, 0.6 * d * h, 0.64 * d * h);
        const real up = mc.rate(real(1003), real(1000), real(mB), p.r, p.r2, p.F);
        const real down = mc.rate(real(1000), real(1003), real(mB), -p.r, p.r2, p.F);
        EXPECT_LT(up, real(0)) << "d=" << d;
        EXPECT_GT(down, real(0)) << "d=" << d;
        // formula, double: 2 delta h cs (rhoA - rhoB) F r2/(r2 + 0.01 h^2) mB/rhoB
        const double ref = 2 * delta * h * cs * 3.0 * double(p.F) * p.r2 / (double(p.r2) + 0.01 * h * h) * mB / 1000.0;
        EXPECT_NEAR(up, ref, 1e-5 * std::abs(ref));
        const real up2 = mc.rate(real(1006), real(1000), real(mB), p.r, p.r2, p.F);
        EXPECT_NEAR(up2, 2.0 * up, 1e-5 * std::abs(2.0 * up));
    }
}

// Fourtakas: a hydrostatic density difference, rho_A - rho_B = rho0 g.r_AB/cs^2,
// gives no diffusion. Float: rho ~ 1000 carries ~6e-5 rounding, against the
// hydrostatic difference of ~1 here, so the residual rate is bounded by 1e-3 of
// the Molteni-Colagrossi rate for the same densities (which it should remove).
TEST(DensityDiffusion, fourtakasZeroForHydrostatic)
{
    const GaussianKernel<2> k(h);
    const DensityDiffusionFourtakas2019 ft(delta, h, cs, rho0, g);
    const DensityDiffusionMolteniColagrossi2009 mc(delta, h, cs);
    int tested = 0;
    for (double zB : {0.0, 0.3, 0.9})
        for (int i = 0; i < 24; ++i)
        {
            const double a = 0.27 * i, d = (0.15 + 0.11 * i) * h;
            const Pair p = pairAt(k, d * std::cos(a), 0, d * std::sin(a));
            // hydrostatic densities of A and B, linearised (compressibility < 1 %)
            const double rhoB = rho0 * (1 + 9.81 * (1.0 - zB) / (cs * cs));
            const double rhoA = rhoB + rho0 * dot(g, dvec(p.r)) / (cs * cs);
            const real fr = ft.rate(real(rhoA), real(rhoB), real(mB), p.r, p.r2, p.F);
            const real mr = mc.rate(real(rhoA), real(rhoB), real(mB), p.r, p.r2, p.F);
            // a small hydrostatic difference leaves only float noise to compare
            if (std::abs(double(p.r.z)) < 0.3 * h) continue;
            ASSERT_NE(mr, real(0));
            EXPECT_LE(std::abs(double(fr)), 1e-3 * std::abs(double(mr))) << "i=" << i << " zB=" << zB;
            ++tested;
        }
    EXPECT_GT(tested, 30);
}

// Fourtakas drives the dynamic part down: A denser than hydrostatic -> rate < 0.
// Without gravity it is Molteni-Colagrossi.
TEST(DensityDiffusion, fourtakasSmoothsDynamicPart)
{
    const GaussianKernel<3> k(h);
    const DensityDiffusionFourtakas2019 ft(delta, h, cs, rho0, g);
    const DensityDiffusionFourtakas2019 ft0(delta, h, cs, rho0, dvec(0, 0, 0));
    const DensityDiffusionMolteniColagrossi2009 mc(delta, h, cs);
    const Pair p = pairAt(k, 0.3 * h, 0.2 * h, 0.7 * h);   // A above B
    const double hydro = rho0 * dot(g, dvec(p.r)) / (cs * cs);   // < 0: A lighter hydrostatically
    const double rhoB = 1000.5;
    // A at +0.5 above its hydrostatic value: loses density; at -0.5: gains
    EXPECT_LT(ft.rate(real(rhoB + hydro + 0.5), real(rhoB), real(mB), p.r, p.r2, p.F), real(0));
    EXPECT_GT(ft.rate(real(rhoB + hydro - 0.5), real(rhoB), real(mB), p.r, p.r2, p.F), real(0));
    // equal densities with A above B: A is too dense for its height -> loses
    EXPECT_LT(ft.rate(real(rhoB), real(rhoB), real(mB), p.r, p.r2, p.F), real(0));
    for (double dr : {-2.0, 0.7, 3.0})
    {
        const real a = ft0.rate(real(rhoB + dr), real(rhoB), real(mB), p.r, p.r2, p.F);
        const real b = mc.rate(real(rhoB + dr), real(rhoB), real(mB), p.r, p.r2, p.F);
        EXPECT_NEAR(a, b, 1e-6 * std::abs(double(b)));
    }
}

TEST(DensityDiffusion, noneIsOff)
{
    static_assert(!NoDensityDiffusion::enabled, "none compiles out of the pair loop");
    const NoDensityDiffusion none;
    EXPECT_EQ(none.rate(real(1010), real(990), real(mB), rvec(0.01f, 0, 0), real(1e-4), real(-100)), real(0));
}
