#include "RestartComparison.H"

#include <gtest/gtest.h>

#include <filesystem>

namespace sphFoam::test
{
namespace fs = std::filesystem;

void expectRestartBitForBit(const std::string& tutorial, const std::string& name, const std::string& T,
                            const std::string& twoT, const std::function<void(const CaseRunner&)>& prepare,
                            const std::string& sphFoamArgs)
{
    CaseRunner a(tutorial, name + "A"), b(tutorial, name + "B");
    for (const auto* c : {&a, &b})
    {
        c->setEntry("system/controlDict", "writeInterval", T);
        prepare(*c);
        ASSERT_EQ(c->run("blockParticles"), 0) << c->logTail("blockParticles");
    }
    a.setEntry("system/controlDict", "endTime", twoT);
    ASSERT_EQ(a.run("sphFoam", sphFoamArgs), 0) << a.logTail("sphFoam");
    b.setEntry("system/controlDict", "endTime", T);
    ASSERT_EQ(b.run("sphFoam", sphFoamArgs), 0) << b.logTail("sphFoam");
    b.setEntry("system/controlDict", "endTime", twoT);
    ASSERT_EQ(b.run("sphFoam", sphFoamArgs), 0) << b.logTail("sphFoam");   // startFrom latestTime: from T
    EXPECT_NE(b.log("sphFoam").find("Reading particles from " + T + "/lagrangian"), std::string::npos)
        << b.logTail("sphFoam");

    const fs::path fa = a.dir() / twoT, fb = b.dir() / twoT;
    ASSERT_TRUE(fs::exists(fa / "uniform" / "time"));
    ASSERT_TRUE(fs::exists(fb / "uniform" / "time"));
    int compared = 0;
    for (const auto& e : fs::directory_iterator(fa / "lagrangian" / "fluid"))
    {
        const fs::path other = fb / "lagrangian" / "fluid" / e.path().filename();
        ASSERT_TRUE(fs::exists(other)) << other;
        EXPECT_TRUE(CaseRunner::readFile(e.path()) == CaseRunner::readFile(other))
            << name << ": fluid field " << e.path().filename() << " differs";
        ++compared;
    }
    EXPECT_GE(compared, 5);   // positions U rho p mass id (and Uprev, rhoPrev, patch where written)
    EXPECT_EQ(CaseRunner::readFile(fa / "uniform" / "time"), CaseRunner::readFile(fb / "uniform" / "time"));
}
} // namespace sphFoam::test
