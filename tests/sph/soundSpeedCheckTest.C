// The start-up warning of a speed of sound too slow for the flow
// (solver/SoundSpeedCheck.H): the speed scale is the fastest particle or the
// free fall of the water's height along g, and the warning comes below 5
// times it, not at or above.
#include "solver/SoundSpeedCheck.H"

#include "ParticleSet.H"
#include "case/SceneParameters.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphFoam;

namespace
{
//- A column of water 1 m high at rest, or with one particle moving at u.
ParticleSet column(double u = 0)
{
    ParticleSet f;
    for (int k = 0; k <= 10; ++k) f.push_back(dvec(0, 0, 0.1 * k), rvec(0, 0, 0), 1000, 0, 1, 0, k);
    f.U[5] = rvec(real(u), 0, 0);
    return f;
}
} // namespace

TEST(SoundSpeedCheck, theScaleIsTheFreeFallOfTheColumnOrTheFastestParticle)
{
    SceneParameters s;
    s.g = dvec(0, 0, -9.81);
    EXPECT_NEAR(flowSpeedScale(s, column()), std::sqrt(2 * 9.81 * 1.0), 1e-9);
    EXPECT_NEAR(flowSpeedScale(s, column(7)), 7.0, 1e-6);
    // Tilted gravity: the height is taken along g, not along z.
    s.g = dvec(9.81 * std::sin(0.5), 0, -9.81 * std::cos(0.5));
    EXPECT_NEAR(flowSpeedScale(s, column()), std::sqrt(2 * 9.81 * std::cos(0.5)), 1e-9);
}

TEST(SoundSpeedCheck, warnsBelowFiveTimesTheScaleOnly)
{
    SceneParameters s;
    s.g = dvec(0, 0, -9.81);
    const double U = std::sqrt(2 * 9.81);
    s.cs = 4.99 * U;
    const std::string w = soundSpeedWarning(s, column());
    EXPECT_NE(w.find("warning: cs"), std::string::npos) << w;
    EXPECT_NE(w.find("transportProperties"), std::string::npos) << w;
    s.cs = 5.01 * U;
    EXPECT_EQ(soundSpeedWarning(s, column()), "");
    s.cs = 63;   // the dam break tutorial: 0.6 m of water, 18 times its free fall
    EXPECT_EQ(soundSpeedWarning(s, column()), "");
}
