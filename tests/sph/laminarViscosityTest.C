// The laminar viscosity of Morris, Fox & Zhu (1997), doc/physics.md §2.2 Eq. (L1),
// on one pair against the formula written out here in double:
//   a_A = -m_B (P_A + P_B) grad_A W + m_B (mu_A + mu_B) (r . grad_A W) / (rho_A rho_B (r^2 + eta^2)) v_AB,
// mu = rho nu; momentum conserved pair by pair; the term along v_AB (a shear
// pair across r feels it, a pure-pressure pair does not); the symmetric form
// (both) against two gather calls; and the Morris time-step bound.
#include "sph/densityDiffusion/DensityDiffusion.H"
#include "sph/kernels/WendlandC4.H"
#include "sph/kernels/Gaussian.H"
#include "sph/options/SchemeOptions.H"
#include "sph/pair/FluidPair.H"
#include "sph/timeStep/TimeStepLimits.H"
#include "sph/viscosity/LaminarMorris1997.H"

#include "dictionary/Dictionary.H"
#include "error/error.H"
#include "case/SceneParameters.H"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace sphFoam;

namespace
{
double magD(const rvec& a) { return std::sqrt(double(magSqr(a))); }

FluidPoint point(rvec v, double rho, double m)
{
    FluidPoint p;
    p.v = v;
    p.rho = real(rho);
    p.m = real(m);
    p.V = real(m / rho);
    const double cs = 20, rho0 = 1000;
    const double pres = cs * cs * rho0 / 7 * (std::pow(rho / rho0, 7) - 1);
    p.P = real(pres / (rho * rho));
    p.c = real(cs * std::pow(rho / rho0, 3));
    return p;
}

//- Wendland C4 gradient factor in double, independent of the header:
//  dW/dr / r = sigma/h^2 (-14/3) (1 + 5/2 q) (1 - q/2)^5 (doc/physics.md Eq. K4).
double c4GradFactor(int dim, double h, double r)
{
    const double pi = 3.14159265358979323846, q = r / h, t = 1 - 0.5 * q;
    if (t <= 0) return 0;
    const double sigma = dim == 2 ? 9.0 / (4 * pi * h * h) : 495.0 / (256 * pi * h * h * h);
    return sigma / (h * h) * (-14.0 / 3.0) * (1 + 2.5 * q) * std::pow(t, 5);
}
} // namespace

TEST(LaminarViscosity, pairMatchesMorrisFormula)
{
    const double h = 0.02, nu = 1e-3, eta2 = 0.01 * h * h;
    using Pair = FluidPair<WendlandC4Kernel<3>, LaminarViscosityMorris1997, NoDensityDiffusion>;
    const Pair pair{WendlandC4Kernel<3>(h), LaminarViscosityMorris1997(nu, h), NoDensityDiffusion()};
    int tested = 0;
    for (int i = 0; i < 40; ++i)
    {
        const double a = 0.47 * i, b = 0.13 * i, d = (0.05 + 0.048 * i) * h;   // up to 1.92 h < 2 h
        const rvec r(real(d * std::cos(a) * std::cos(b)), real(d * std::sin(b)), real(d * std::sin(a) * std::cos(b)));
        const real r2 = magSqr(r);
        ASSERT_LT(r2, pair.kernel.support2());
        const FluidPoint A = point(rvec(real(0.3 * std::sin(i)), real(0.1), real(-0.2)), 1000.0 + 0.4 * i, 8e-6);
        const FluidPoint B = point(rvec(real(-0.1), real(0.2 * std::cos(i)), real(0.25)), 1004.0 - 0.3 * i, 9e-6);
        FluidRates out;
        pair(A, B, r, r2, out);

        const dvec rd(r), vAB(A.v - B.v);
        const double rr2 = dot(rd, rd), F = c4GradFactor(3, h, std::sqrt(rr2));
        const double rhoA = A.rho, rhoB = B.rho, muA = rhoA * nu, muB = rhoB * nu;
        const dvec gradW = F * rd;
        const dvec pressure = -double(B.m) * (double(A.P) + double(B.P)) * gradW;
        const dvec viscous = double(B.m) * (muA + muB) * dot(rd, gradW) / (rhoA * rhoB * (rr2 + eta2)) * vAB;
        const dvec expect = pressure + viscous;
        const double scale = std::sqrt(dot(pressure, pressure)) + std::sqrt(dot(viscous, viscous));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.acc[c], expect[c], 2e-5 * scale) << "i=" << i << " c=" << c;
        // the viscous part alone, at a tolerance of its own size
        const FluidPoint A0 = point(A.v, 1000.0, 8e-6), B0 = point(B.v, 1000.0, 9e-6);   // P = 0
        FluidRates v0;
        pair(A0, B0, r, r2, v0);
        const dvec visc0 = double(B0.m) * 2 * 1000.0 * nu * dot(rd, gradW) / (1000.0 * 1000.0 * (rr2 + eta2)) * vAB;
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(v0.acc[c], visc0[c], 1e-5 * std::sqrt(dot(visc0, visc0)) + 1e-12) << "i=" << i;
        EXPECT_NEAR(out.drho, double(B.m) * dot(vAB, rd) * F, 1e-5 * std::abs(double(B.m) * dot(vAB, rd) * F));
        EXPECT_NEAR(out.muMax, std::abs(h * dot(vAB, rd) / (rr2 + eta2)), 1e-5 * std::abs(h * dot(vAB, rd) / (rr2 + eta2)));
        ++tested;
    }
    EXPECT_EQ(tested, 40);
}

// Momentum pair by pair (m_A a_A + m_B a_B = 0) and the viscous term's
// direction: with no pressure it opposes v_AB (F < 0), dissipating kinetic
// energy: m_A v_A . a_A + m_B v_B . a_B < 0.
TEST(LaminarViscosity, conservesMomentumAndDissipates)
{
    const double h = 0.05;
    using Pair = FluidPair<GaussianKernel<2>, LaminarViscosityMorris1997, NoDensityDiffusion>;
    const Pair pair{GaussianKernel<2>(h), LaminarViscosityMorris1997(1e-2, h), NoDensityDiffusion()};
    for (int i = 0; i < 50; ++i)
    {
        const double a = 0.29 * i, d = (0.1 + 0.055 * i) * h;
        const rvec r(real(d * std::cos(a)), 0, real(d * std::sin(a)));
        const double mA = 0.0025, mB = 0.0031;
        const FluidPoint A = point(rvec(real(0.3 * std::sin(i)), 0, real(-0.2)), 1000.0, mA);
        const FluidPoint B = point(rvec(real(-0.1), 0, real(0.25 * std::cos(3 * i))), 1000.0, mB);
        FluidRates rA, rB, sA, sB;
        pair(A, B, r, magSqr(r), rA);
        pair(B, A, -r, magSqr(r), rB);
        pair.both(A, B, r, magSqr(r), sA, sB);
        const rvec pA = real(mA) * rA.acc, pB = real(mB) * rB.acc;
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_NEAR(pA[c] + pB[c], 0.0, 1e-6 * magD(pA)) << "i=" << i;
            EXPECT_NEAR(sA.acc[c], rA.acc[c], 1e-6 * magD(rA.acc)) << "both, A, i=" << i;
            EXPECT_NEAR(sB.acc[c], rB.acc[c], 1e-6 * magD(rB.acc)) << "both, B, i=" << i;
        }
        const double power = mA * dot(dvec(A.v), dvec(rA.acc)) + mB * dot(dvec(B.v), dvec(rB.acc));
        EXPECT_LT(power, 0.0) << "i=" << i;
    }
}

// Morris et al.: dt <= 0.125 h^2 / nu; the artificial viscosity has no bound
// of its own. stableTimeStep takes the smaller.
TEST(LaminarViscosity, timeStepBound)
{
    struct Scene
    {
        double hv, nu;
        double h() const { return hv; }
    };
    const Scene s{0.01, 1e-2};
    EXPECT_NEAR(LaminarViscosityMorris1997::maxTimeStep(s), 0.125 * 1e-4 / 1e-2, 1e-15);
    EXPECT_GE(MonaghanArtificialViscosity::maxTimeStep(s), 1e300);
    StepLimits l;
    l.maxAcc = 9.81;
    l.maxMu = 0;
    const double cfl = stableTimeStep(l, 0.01, 20, 0.2);
    EXPECT_EQ(stableTimeStep(l, 0.01, 20, 0.2, 1e300), cfl);
    EXPECT_EQ(stableTimeStep(l, 0.01, 20, 0.2, 1e-5), 1e-5);
}

// The options table lists the new options once; their names are what the
// case files say.
TEST(OptionsTable, listsKernelsAndViscosities)
{
    const auto k = optionNames(options::Kernels{});
    const auto v = optionNames(options::Viscosities{});
    EXPECT_EQ(joinNames(k), "gaussian, wendlandC2, cubicSpline, wendlandC4");
    EXPECT_EQ(joinNames(v), "artificial, laminar");
    double support = 0;
    EXPECT_TRUE(pickOption(options::Kernels{}, "wendlandC4", [&](auto t) { support = decltype(t)::type::supportInH; return true; }));
    EXPECT_EQ(support, 2.0);
    EXPECT_FALSE(pickOption(options::Kernels{}, "quintic", [](auto) { return true; }));
}

namespace
{
//- The message readSchemes gives for a sphSchemes text ("" when it reads).
std::string schemesError(const std::string& text, SceneParameters* out = nullptr)
{
    SceneParameters s;
    s.dx = 0.01;
    try
    {
        s.readSchemes(Dictionary::parse(text, "system/sphSchemes"));
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    if (out) *out = s;
    return "";
}
} // namespace

// The case's viscosity entry: the type from the table (default artificial),
// then the model's own coefficients; an unknown type or a missing nu names
// file, line, keyword and what is valid.
TEST(OptionsTable, readsTheViscosityFromTheTable)
{
    SceneParameters s;
    EXPECT_EQ(schemesError("viscosity { type laminar; nu 2e-6; }", &s), "");
    EXPECT_EQ(s.viscosity, "laminar");
    EXPECT_EQ(s.nu, 2e-6);
    EXPECT_NEAR(s.modelTimeStep(), 0.125 * 1e-4 / 2e-6, 1e-9);
    EXPECT_EQ(schemesError("viscosity { alpha 0.02; }", &s), "");
    EXPECT_EQ(s.viscosity, "artificial");
    EXPECT_EQ(s.alpha, 0.02);
    EXPECT_GE(s.modelTimeStep(), 1e300);
    EXPECT_EQ(schemesError("kernel wendlandC4;", &s), "");
    EXPECT_EQ(s.support(), 2 * 0.01);

    const std::string unknown = schemesError("kernel gaussian;\nviscosity\n{\n    type turbulent;\n}\n");
    for (const char* part : {"system/sphSchemes:4", "type", "turbulent", "artificial", "laminar"})
        EXPECT_NE(unknown.find(part), std::string::npos) << part << " not in: " << unknown;
    const std::string noNu = schemesError("viscosity { type laminar; }");
    EXPECT_NE(noNu.find("nu"), std::string::npos) << noNu;
    const std::string badNu = schemesError("viscosity { type laminar; nu -1; }");
    EXPECT_NE(badNu.find("positive kinematic viscosity"), std::string::npos) << badNu;
    const std::string kernel = schemesError("kernel quintic;");
    for (const char* part : {"kernel", "quintic", "gaussian", "wendlandC2", "cubicSpline", "wendlandC4"})
        EXPECT_NE(kernel.find(part), std::string::npos) << part << " not in: " << kernel;
}
