// Dam break against Martin & Moyce (1952) (issue "SPH core", Done-when 5):
// `postProcess -func damBreakFront` on the tutorial: the surge front
// Z = x_front/a over T = t sqrt(2g/a) in [0.8, 3] (a = the initial front + dx/2
// from the wall: 0.98 m, blockParticles centring 24 layers of dx = 0.04 in the box),
// RMS against the measurements raw <= 0.30 and,
// after the best single time shift, <= 0.08. The raw error is dominated by the
// experiment's own start (a gate lifted in finite time: every SPH front runs
// ahead): PySPH 1.0b1's WCSPH example, scored by the same metric
// (benchmarks/peers/pysphDamBreak2D.py) at dx = 0.03, gives 0.22 raw,
// 0.014 shifted; this solver 0.25 and 0.016 there, and 0.225, 0.017 at the
// tutorial's dx = 0.04 with Verlet (benchmarks/results, 2026-12-14).
#include "CaseRunner.H"

#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>

using namespace sphFoam;

TEST(DamBreak, surgeFrontFollowsMartinMoyce)
{
    test::CaseRunner c("damBreak/damBreak2D", "damBreak");
    ASSERT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
    ASSERT_EQ(c.run("sphFoam"), 0) << c.logTail("sphFoam");
    ASSERT_EQ(c.run("postProcess", "-func damBreakFront"), 0) << c.logTail("postProcess");
    const Dictionary s = Dictionary::read(c.dir() / "postProcessing/damBreakFront/0/summary.dat");
    const double raw = s.get<double>("rawRms"), shifted = s.get<double>("shiftedRms");
    std::cout << "[ figures ] dam break: column a = " << s.get<double>("a") << " m, raw RMS " << raw
              << ", shifted RMS " << shifted << " at dT = " << s.get<double>("shift") << " over "
              << s.get<double>("points") << " points" << std::endl;
    EXPECT_GE(s.get<double>("points"), 3);
    EXPECT_NEAR(s.get<double>("a"), 0.98, 1e-6);
    EXPECT_LE(raw, 0.30);
    EXPECT_LE(shifted, 0.08);
}
