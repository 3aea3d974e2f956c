// fitCalibration on synthetic runs made by the design procedure itself: each
// run's profile slope obeys a known Calpha law (Eq. 28-29) and its C_rough is
// Eq. 25's for a known Ce, so the fit must return that law and that Ce; runs
// marked for the other fit only must not move it.
#include "CalibrationFit.H"
#include "Crough.H"
#include "ks.H"
#include "manning.H"
#include "velocityProfile.H"

#include "error/error.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphFoam::openChannel;

namespace
{
CalibrationRun synthetic(double alpha, double Da, double n, const CalphaLaw& law, double Ce)
{
    CalibrationRun r;
    r.alpha = alpha;
    r.Da = Da;
    r.S0 = 0.01;
    r.H = 0.5756;
    r.n = n;
    r.V = std::pow(r.H, 2.0 / 3.0) * std::sqrt(r.S0) / n;   // Manning, Eq. 11
    r.q = r.V * r.H;
    r.vstar = std::sqrt(9.81 * r.H * r.S0);
    r.ks = ksFromNStrickler(n);
    r.a = r.vstar * aOverVstar(Calpha(law, alpha), Da);
    r.b = profileIntercept(r.V, r.a, r.H, r.ks);
    r.Crough = Crough(r.S0, r.H, Ce * Da * r.H, r.a, r.b, r.ks);   // Eq. 25
    return r;
}
} // namespace

TEST(CalibrationFit, recoversTheLawAndCeOfSyntheticRuns)
{
    const CalphaLaw law{-350, 4.9};
    const double Ce = 0.37;
    std::vector<CalibrationRun> runs;
    for (double alpha : {0.002, 0.003, 0.004, 0.006}) runs.push_back(synthetic(alpha, 0.1, 0.022, law, Ce));
    for (double n : {0.013, 0.018, 0.026}) runs.push_back(synthetic(0.0025, 0.1, n, law, Ce));
    // A run for the law only, with a different Ce: must not move the median.
    runs.push_back(synthetic(0.005, 0.1, 0.02, law, 0.9));
    runs.back().forCe = false;
    // A run for Ce only, off the law (a/v* 30 % high): must not move the law.
    CalibrationRun off = synthetic(0.0025, 0.1, 0.02, CalphaLaw{-350 / 1.3, 4.9 / 1.3}, Ce);
    off.forLaw = false;
    runs.push_back(off);

    const CalibrationFitResult f = fitCalibration(runs);
    EXPECT_NEAR(f.calpha.slope, law.slope, 1e-6 * std::abs(law.slope));
    EXPECT_NEAR(f.calpha.intercept, law.intercept, 1e-9 * law.intercept);
    EXPECT_LT(f.CalphaRms, 1e-9);
    // Every law-consistent run gives back Ce (Eq. 23 inverts Eq. 25).
    for (std::size_t i = 0; i + 2 < runs.size(); ++i) EXPECT_NEAR(f.Ce[i], Ce, 1e-6) << "run " << i;
    EXPECT_NEAR(f.Ce[runs.size() - 2], 0.9, 1e-6);
    EXPECT_NEAR(f.CeMedian, Ce, 0.05);   // the off-law run is one of five Ce runs
}

TEST(CalibrationFit, oneAlphaGivesAFlatLawAndTooFewRunsFail)
{
    const CalphaLaw law{0, 3.0};
    std::vector<CalibrationRun> runs{synthetic(0.01, 0.1, 0.02, law, 0.4), synthetic(0.01, 0.1, 0.015, law, 0.4)};
    const CalibrationFitResult f = fitCalibration(runs);
    EXPECT_EQ(f.calpha.slope, 0);
    EXPECT_NEAR(f.calpha.intercept, 3.0, 1e-9);
    EXPECT_THROW(fitCalibration({runs[0]}), sphFoam::FatalError);
}
