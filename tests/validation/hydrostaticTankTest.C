// Hydrostatic tank (issue "SPH core", Done-when 4): 1 m x 1 m of still water
// behind Lennard-Jones walls, dx = 0.02 m. After 5 s the interior pressure must
// follow rho0 g (H - z) within 1.5 % RMS of rho0 g H, and no particle may leave
// the tank: `postProcess -func hydrostaticPressure` over the last second's five
// snapshots (each particle's pressure and height averaged over them: the
// tank's residual sloshing, whose phase at one instant depends on round-off,
// 1.3 % at 5 s in the release build and 1.7 % in the sanitizer build, averages
// out; a wrong pressure does not), particles 5 dx and more from walls, bed and surface.
#include "CaseRunner.H"

#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>

using namespace sphFoam;

TEST(HydrostaticTank, pressureIsHydrostaticAfterFiveSeconds)
{
    test::CaseRunner c("validation/hydrostaticTank2D", "hydrostaticTank");
    c.setEntry("system/controlDict", "endTime", "5");
    c.setEntry("system/controlDict", "writeInterval", "0.25");
    ASSERT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
    ASSERT_EQ(c.run("sphFoam"), 0) << c.logTail("sphFoam");
    ASSERT_EQ(c.run("postProcess", "-func hydrostaticPressure -time 4:"), 0) << c.logTail("postProcess");
    const Dictionary s = Dictionary::read(c.dir() / "postProcessing/hydrostaticPressure/5/summary.dat");
    const double rms = s.get<double>("rmsError");
    std::cout << "[ figures ] hydrostatic tank: H = " << s.get<double>("H") << " m, interior pressure RMS error (4-5 s "
              << "average) = " << 100 * rms << " % of rho0 g H over " << s.get<double>("compared") << " particles, "
              << s.get<double>("outside") << " outside" << std::endl;
    EXPECT_EQ(s.get<double>("snapshots"), 5);
    EXPECT_EQ(s.get<double>("outside"), 0);
    EXPECT_GT(s.get<double>("compared"), 1000);
    EXPECT_LE(rms, 0.015);
}
