// The inflow/outflow channel (tutorials/openChannel/inflowChannel2D): the inlet
// feeds q = 2 m^2/s at the design's normal depth into a 12 m friction channel
// (n = 0.02 by design), the outlet lets the flow leave. After the start's
// transient (a particle crosses the channel in 3.5 s) the reach from 3 to
// 10.8 m must carry the inflow and show the design's roughness.
#include "CaseRunner.H"

#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

using namespace sphFoam;

TEST(InflowChannel, reachCarriesTheInflowAtTheDesignRoughness)
{
    test::CaseRunner c("openChannel/inflowChannel2D", "inflowChannel");
    c.setEntry("system/controlDict", "endTime", "8");
    ASSERT_EQ(c.run("channelDesign"), 0) << c.logTail("channelDesign");
    ASSERT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
    setenv("OMP_NUM_THREADS", "1", 1);   // ~2,000 particles: one thread is the fastest here
    ASSERT_EQ(c.run("sphFoam"), 0) << c.logTail("sphFoam");
    ASSERT_EQ(c.run("postProcess", "-func openChannel -time '5:' -average"), 0) << c.logTail("postProcess");

    const std::string log = c.log("sphFoam");
    EXPECT_EQ(log.find("outside the domain"), std::string::npos) << "particles leaked";
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("Open boundaries: ([0-9]+) particles came in through the inlet, "
                                                     "([0-9]+) left through the outlet")));
    const long in = std::stol(m[1]), out = std::stol(m[2]);
    // 8 s at 3.4657 m/s, 10 layers of dx = 0.057708 m: 4,804 in; the channel
    // holds ~2,080, so about as many left (the start's fluid and the new).
    EXPECT_NEAR(double(in), 8 * 3.4657 / 0.057708 * 10, 10.0);
    EXPECT_NEAR(double(out), double(in), 0.1 * double(in));

    const Dictionary design = Dictionary::read(c.dir() / "system/channelDesign");
    const Dictionary summary = Dictionary::read(c.dir() / "postProcessing/openChannel/8/summary.dat");
    const double q = summary.get<double>("q"), H = summary.get<double>("H"), n = summary.get<double>("n");
    std::cout << "[ figures ] inflow channel, reach 3-10.8 m, t = 5-8 s: q " << q << " m^2/s (inflow 2), H " << H
              << " m (normal depth " << design.get<double>("H") << "), n " << n << " (design 0.02)" << std::endl;
    // Continuity: the reach carries what the inlet gives, to the sections'
    // sampling noise (~1 % between snapshots).
    EXPECT_NEAR(q, 2.0, 0.02 * 2.0);
    // The roughness: n within 10 % of the design (the periodic calibration
    // runs hold it to ~5 %; the inflow's boundary layer is still developing).
    EXPECT_NEAR(n, 0.02, 0.1 * 0.02);
    EXPECT_NEAR(H, design.get<double>("H"), 0.05 * design.get<double>("H"));
}
