// Lennard-Jones-only channel (paper Fig. 3; issue "SPH core", Done-when 6): a 1 %
// sloped periodic channel with a frictionless LJ bed never reaches a steady
// state: the mean velocity keeps rising over 20 s of flow.
#include "CaseRunner.H"

#include "timeFolders/TimeFolderReader.H"
#include "timeFolders/TimeName.H"

#include <gtest/gtest.h>

using namespace sphFoam;

TEST(LjOnlyChannel, meanVelocityKeepsRising)
{
    test::CaseRunner c("openChannel/ljOnlyChannel2D", "ljOnlyChannel");
    c.setEntry("system/controlDict", "writeInterval", "5");
    ASSERT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
    ASSERT_EQ(c.run("sphFoam"), 0) << c.logTail("sphFoam");

    std::vector<double> t, U;
    for (const auto& d : io::listTimeFolders(c.dir()))
    {
        const io::FieldSet f = io::readCloud(c.dir(), d.name, "fluid");
        double sum = 0;
        for (const auto& u : f.vectors.at("U")) sum += u.x;
        t.push_back(d.value);
        U.push_back(sum / double(f.size()));
        std::cout << "[ figures ] LJ-only channel: t = " << d.value << " s, mean U = " << U.back() << " m/s" << std::endl;
    }
    ASSERT_EQ(t.size(), 5u);   // 0, 5, 10, 15, 20
    ASSERT_NEAR(t.back(), 20.0, 1e-9);
    const double gx = 0.098095;
    for (std::size_t k = 1; k < U.size(); ++k)
    {
        // Rising in every 5 s window, by at least a quarter of frictionless
        // acceleration (g sin(theta) 5 s = 0.49 m/s): no approach to a steady state.
        EXPECT_GT(U[k] - U[k - 1], 0.25 * gx * 5) << "between t = " << t[k - 1] << " and " << t[k];
    }
}
