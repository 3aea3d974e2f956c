// The vector pair loop against the scalar one (SPHFOAM_CPU_VECTOR=off) on
// every single-case tutorial after ~40-100 steps of sphFoam: the same case,
// the same start, only the loop differs, so the runs may differ by float
// round-off grown over the steps and no more. Bound: 1e-4 dx in position and
// 1e-4 max|U| in velocity (measured: 1e-7 to 1e-5 dx; a missed or doubled
// pair, a wrong lane or a term off by 1e-3 moves particles by far more in
// these steps; the dam break at 527 steps, a chaotic flow, is at 5.6e-5 dx).
// The Lennard-Jones-only channel settles onto its stiff walls in its first
// steps and multiplies round-off ~10x every 2.5 ms (max |dU| 3e-8, 4e-7,
// 4e-6, 5e-4 m/s at 2.5, 5, 10, 20 ms): it is compared at 10 ms.
#include "validation/CaseRunner.H"
#include "validation/RunComparison.H"

#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

using namespace sphFoam;

namespace
{
struct Tutorial
{
    std::string path;     //!< below tutorials/
    std::string endTime;  //!< ~40-100 steps of its time step
    std::vector<std::string> pre;
};

std::ostream& operator<<(std::ostream& os, const Tutorial& t) { return os << t.path; }

class VectorAgainstScalar : public ::testing::TestWithParam<Tutorial>
{
};

int runWith(const test::CaseRunner& c, bool scalar)
{
    setenv("OMP_NUM_THREADS", "1", 1);
    if (scalar) setenv("SPHFOAM_CPU_VECTOR", "off", 1);
    const int rc = c.run("sphFoam", "-backend cpu");
    unsetenv("SPHFOAM_CPU_VECTOR");
    unsetenv("OMP_NUM_THREADS");
    return rc;
}
} // namespace

TEST_P(VectorAgainstScalar, agreeToRoundOff)
{
    if (std::getenv("SPHFOAM_CPU_VECTOR")) GTEST_SKIP() << "SPHFOAM_CPU_VECTOR is set";
    const Tutorial& t = GetParam();
    const std::string name = std::filesystem::path(t.path).filename().string();
    test::CaseRunner vector(t.path, name + "Vector");
    test::CaseRunner scalar(t.path, name + "Scalar");
    for (const auto* c : {&vector, &scalar})
    {
        c->setEntry("system/controlDict", "endTime", t.endTime);
        c->setEntry("system/controlDict", "writeInterval", t.endTime);
        for (const auto& app : t.pre) ASSERT_EQ(c->run(app), 0) << c->logTail(app);
    }
    ASSERT_EQ(runWith(vector, false), 0) << vector.logTail("sphFoam");
    ASSERT_EQ(runWith(scalar, true), 0) << scalar.logTail("sphFoam");
    ASSERT_NE(vector.log("sphFoam").find("pair loop vector"), std::string::npos) << vector.logTail("sphFoam", 40);
    ASSERT_NE(scalar.log("sphFoam").find("pair loop scalar"), std::string::npos) << scalar.logTail("sphFoam", 40);

    const double dx = Dictionary::read(vector.dir() / "constant/domain").get<double>("dx");
    const test::RunDifference d = test::compareRuns(scalar.dir(), vector.dir(), t.endTime);
    std::printf("[ figures ] %s at t = %s: %zu particles, vector against scalar: max |dx| = %.3g dx, max |dU| = %.3g of "
                "max |U| (%.3g m/s)\n",
                t.path.c_str(), t.endTime.c_str(), d.reference, d.maxDx / dx, d.maxDU / d.maxU, d.maxU);
    EXPECT_EQ(d.other, d.reference);
    EXPECT_EQ(d.missing, 0u);
    EXPECT_GT(d.maxU, 0.0);
    EXPECT_LE(d.maxDx / dx, 1e-4);
    EXPECT_LE(d.maxDU / d.maxU, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(
    Tutorials, VectorAgainstScalar,
    ::testing::Values(Tutorial{"validation/hydrostaticTank2D", "0.02", {"blockParticles"}},
                      Tutorial{"damBreak/damBreak2D", "0.01", {"blockParticles"}},
                      Tutorial{"openChannel/ljOnlyChannel2D", "0.01", {"blockParticles"}},
                      Tutorial{"openChannel/periodicChannel2D", "0.02", {"channelDesign", "blockParticles"}},
                      Tutorial{"openChannel/inflowChannel2D", "0.02", {"channelDesign", "blockParticles"}},
                      Tutorial{"openChannel/paperChannel2D", "0.0005", {"blockParticles"}},
                      Tutorial{"openChannel/periodicChannel3D", "0.02", {"channelDesign", "blockParticles"}},
                      Tutorial{"openChannel/rectangularChannel3D", "0.02", {"channelDesign", "blockParticles"}},
                      Tutorial{"openChannel/trapezoidalChannel3D", "0.02", {"channelDesign", "blockParticles"}}),
    [](const ::testing::TestParamInfo<Tutorial>& i) { return std::filesystem::path(i.param.path).filename().string(); });
