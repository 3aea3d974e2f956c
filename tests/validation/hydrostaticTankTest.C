// Hydrostatic tank (issue "SPH core", Done-when 4): 1 m x 1 m of still water
// behind Lennard-Jones walls, dx = 0.02 m. After 5 s the interior pressure must
// follow rho0 g (H - z) within 1.5 % RMS of rho0 g H, and no particle may leave
// the tank.
#include "CaseRunner.H"

#include "timeFolders/TimeFolderReader.H"
#include "timeFolders/TimeName.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sphFoam;

TEST(HydrostaticTank, pressureIsHydrostaticAfterFiveSeconds)
{
    test::CaseRunner c("validation/hydrostaticTank2D", "hydrostaticTank");
    c.setEntry("system/controlDict", "endTime", "5");
    c.setEntry("system/controlDict", "writeInterval", "5");
    ASSERT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
    ASSERT_EQ(c.run("sphFoam"), 0) << c.logTail("sphFoam");

    const auto times = io::listTimeFolders(c.dir());
    ASSERT_FALSE(times.empty());
    ASSERT_NEAR(times.back().value, 5.0, 1e-9);
    const io::FieldSet f = io::readCloud(c.dir(), times.back().name, "fluid");
    const auto& x = f.positions;
    const auto& p = f.scalars.at("p");

    // Not one particle outside the tank (walls at x = 0, x = 1, z = 0).
    std::size_t outside = 0;
    double zTop = -1e300;
    for (const auto& xi : x)
    {
        if (!(xi.x > 0 && xi.x < 1 && xi.z > 0 && xi.z < 1.2)) ++outside;
        zTop = std::max(zTop, xi.z);
    }
    EXPECT_EQ(outside, 0u);

    // Free surface: the top particle layer's centre lies dx/2 below it.
    const double rho0 = 1000, g = 9.81, dx = 0.02;
    const double H = zTop + 0.5 * dx;
    // Interior: a kernel support (3 dx) and more away from walls, bed and surface.
    double sum2 = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        if (x[i].x < 0.1 || x[i].x > 0.9 || x[i].z < 0.1 || x[i].z > H - 0.1) continue;
        const double e = p[i] - rho0 * g * (H - x[i].z);
        sum2 += e * e;
        ++n;
    }
    ASSERT_GT(n, 1000u);
    const double rms = std::sqrt(sum2 / double(n)) / (rho0 * g * H);
    std::cout << "[ figures ] hydrostatic tank: H = " << H << " m, interior pressure RMS error = " << 100 * rms
              << " % of rho0 g H over " << n << " particles, " << outside << " outside" << std::endl;
    EXPECT_LE(rms, 0.015);
}
