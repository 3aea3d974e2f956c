// Manning, normal depth, hydraulic radius, v*, log law, ks <-> n (doc/physics.md §4.1-4.4, §4.6: Eqs. 10-15, 21).
#include "Calpha.H"
#include "hydraulicRadius.H"
#include "ks.H"
#include "logLaw.H"
#include "manning.H"
#include "nut.H"
#include "openChannelConstants.H"
#include "vstar.H"

#include "error/error.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphFoam::openChannel;

TEST(openChannelHydraulics, normalDepthWideRoundTrip)
{
    for (double q : {0.5, 2.0, 10.0, 120.0})
        for (double n : {0.008, 0.02, 0.035})
            for (double S0 : {0.001, 0.01, 0.05})
            {
                const double H = normalDepthWide(q, S0, n);
                // Eq. 11: q = V H with V = R_h^{2/3} S^{1/2} / n, R_h = H
                EXPECT_NEAR(manningVelocity(H, S0, n) * H, q, 1e-12 * q);
                EXPECT_NEAR(manningSlope(H, q / H, n), S0, 1e-12 * S0);
                EXPECT_NEAR(manningN(H, S0, q / H), n, 1e-12 * n);
            }
}

TEST(openChannelHydraulics, normalDepthRectangular)
{
    for (double B : {0.5, 3.0, 20.0})
    {
        const Section s = Section::rectangular(B);
        const double H = normalDepth(s, 10, 0.01, 0.02);
        const double Rh = hydraulicRadius(s, H);
        EXPECT_NEAR(Rh, B * H / (B + 2 * H), 1e-14);
        EXPECT_NEAR(H * manningVelocity(Rh, 0.01, 0.02), 10, 1e-9);
        EXPECT_GT(H, normalDepthWide(10, 0.01, 0.02));   // side walls slow the flow
    }
}

TEST(openChannelHydraulics, rectangularTendsToWide)
{
    const double H = 1.5;
    EXPECT_NEAR(hydraulicRadiusRectangular(1e9, H), hydraulicRadiusWide(H), 1e-8);
    EXPECT_DOUBLE_EQ(hydraulicRadius(Section::wideChannel(), H), H);
    EXPECT_NEAR(normalDepth(Section::rectangular(1e9), 10, 0.01, 0.02), normalDepthWide(10, 0.01, 0.02), 1e-7);
}

TEST(openChannelHydraulics, vstarFroudeLogLaw)
{
    EXPECT_NEAR(vstar(1.516, 0.01), std::sqrt(9.81 * 1.516 * 0.01), 1e-15);
    EXPECT_NEAR(froude(6.6, 1.516), 6.6 / std::sqrt(9.81 * 1.516), 1e-15);
    // Eq. 12 at z = ks is 8.5 v*; Eq. 13 at 11 R_h / ks = 1000 is (v*/κ) ln 1000.
    EXPECT_NEAR(logLawVelocity(0.01, 0.4, 0.01), 8.5 * 0.4, 1e-14);
    EXPECT_NEAR(logLawMeanVelocity(0.4, 1.0, 0.011), 0.4 / kappa * std::log(1000.0), 1e-12);
    EXPECT_NEAR(shearStress(0, 2, 0.01), 9.81 * 2 * 0.01, 1e-15);
}

TEST(openChannelHydraulics, ksFromNBothForms)
{
    // Strickler: n = ks^{1/6}/(8.1 √g) and back.
    const double ks = ksFromNStrickler(0.02);
    EXPECT_NEAR(ks, 0.01706, 0.000005);
    EXPECT_NEAR(nFromKsStrickler(ks), 0.02, 1e-15);
    // logLaw: Manning with n from the log form is the log law's mean velocity (Eq. 13).
    for (double Rh : {0.3, 1.5, 6.0})
        for (double n : {0.012, 0.02, 0.03})
        {
            const double k = ksFromNLogLaw(n, Rh);
            EXPECT_NEAR(nFromKsLogLaw(k, Rh), n, 1e-12);
            EXPECT_NEAR(manningVelocity(Rh, 0.01, n), logLawMeanVelocity(vstar(Rh, 0.01), Rh, k), 1e-10);
            EXPECT_EQ(ksFromN(RoughnessLaw::logLaw, n, Rh), k);
        }
    EXPECT_EQ(roughnessLawFromName("logLaw"), RoughnessLaw::logLaw);
    EXPECT_EQ(roughnessLawName(RoughnessLaw::strickler), "strickler");
    EXPECT_THROW(roughnessLawFromName("colebrook"), sphFoam::FatalError);
    EXPECT_THROW(nFromKsLogLaw(20, 1), sphFoam::FatalError);   // 11 R_h < ks
}

TEST(openChannelHydraulics, parabolicNut)
{
    const double H = 2, S0 = 0.01, a = 1;
    EXPECT_NEAR(nutMax(H, S0, a), 9.81 * S0 * H * H / (4 * a), 1e-15);
    EXPECT_NEAR(nut(0.3, H, S0, a), 9.81 * S0 / a * (H - 0.3) * 0.3, 1e-15);
    EXPECT_EQ(nut(0, H, S0, a), 0);
    EXPECT_NEAR(diffusionTime(H, S0, a), 4 * a / (9.81 * S0), 1e-12);
}

// g is a parameter of every formula that has one (a case's constant/g, e.g. the
// Moon's 1.62 m/s^2), 9.81 only when left out (the design procedure).
TEST(openChannelHydraulics, gravityIsHonoured)
{
    const double g = 1.62, Rh = 1.516, S0 = 0.01, H = 2, a = 1;
    EXPECT_NEAR(vstar(Rh, S0, g), std::sqrt(1.62 * Rh * S0), 1e-15);
    EXPECT_NEAR(vstar(Rh, S0, g) / vstar(Rh, S0), std::sqrt(1.62 / 9.81), 1e-15);
    EXPECT_NEAR(froude(6.6, Rh, g), 6.6 / std::sqrt(1.62 * Rh), 1e-15);
    EXPECT_NEAR(shearStress(0, H, S0, g), 1.62 * H * S0, 1e-15);
    EXPECT_NEAR(nut(0.3, H, S0, a, g), 1.62 * S0 / a * (H - 0.3) * 0.3, 1e-15);
    EXPECT_NEAR(diffusionTime(H, S0, a, g), 4 * a / (1.62 * S0), 1e-12);
    // Strickler's n = ks^{1/6}/(8.1 sqrt g) and the log form, both ways.
    EXPECT_NEAR(ksFromNStrickler(0.02, g), std::pow(8.1 * std::sqrt(1.62) * 0.02, 6), 1e-15);
    EXPECT_NEAR(nFromKsStrickler(ksFromNStrickler(0.02, g), g), 0.02, 1e-15);
    const double k = ksFromNLogLaw(0.02, Rh, g);
    EXPECT_NEAR(k, 11 * Rh * std::exp(-kappa * std::pow(Rh, 1.0 / 6.0) / (0.02 * std::sqrt(1.62))), 1e-15);
    EXPECT_NEAR(nFromKs(RoughnessLaw::logLaw, k, Rh, g), 0.02, 1e-12);
    // Manning's V (no g) is the log law's mean velocity with that g's v* and ks (Eq. 13).
    EXPECT_NEAR(manningVelocity(Rh, S0, 0.02), logLawMeanVelocity(vstar(Rh, S0, g), Rh, k), 1e-10);
}

TEST(openChannelHydraulics, CalphaLaw)
{
    const CalphaLaw paper;
    EXPECT_DOUBLE_EQ(Calpha(paper, 0.01), 8);     // Eq. 26: a/v* = 1/(8 Da) at α = 0.01
    EXPECT_DOUBLE_EQ(DaOnCriterion(8), 0.05);     // Eq. 27
    EXPECT_DOUBLE_EQ(aOverVstar(8, 0.05), 1 / kappa);
    EXPECT_NEAR(alphaFromCalpha(paper, Calpha(paper, 0.0123)), 0.0123, 1e-15);
    EXPECT_DOUBLE_EQ(similarityRatio(8, 0.05), 1);
}
