// A fixed time step needs no step limits, so the time loop reads them only
// every guard interval (Integrator::advance's readLimits; for the CUDA back
// end a wait on the device less per step). The first evaluation then is an
// evaluateRates(): the same rates, the state the same to the bit, and its
// pairs still counted (takeUnreportedPairs).
#include "CpuBackendFactory.H"
#include "../gpu/GpuScenes.H"

#include "solver/Backend.H"
#include "solver/Integrator.H"
#include "sph/timeStep/TimeStepLimits.H"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

using namespace sphFoam;
using namespace sphFoam::gpuTest;

namespace
{
template<class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
} // namespace

class FixedTimeStep : public ::testing::TestWithParam<std::string>
{
};

TEST_P(FixedTimeStep, stepsWithoutReadingTheLimitsAsWithReadingThem)
{
    Scene c = damBreak2D(0.02);
    c.scene.integrator = GetParam();
    const double dt = stableTimeStep(makeCpuBackend(c.scene, c.fluid, c.boundary)->evaluate(), c.scene.h(), c.scene.cs,
                                     c.scene.CFL);
    const auto fixed = [dt](const StepLimits&) { return dt; };
    auto reading = makeCpuBackend(c.scene, c.fluid, c.boundary);
    auto skipping = makeCpuBackend(c.scene, c.fluid, c.boundary);
    auto ir = Integrator::New(GetParam(), c.scene.verletEulerInterval);
    auto is = Integrator::New(GetParam(), c.scene.verletEulerInterval);
    unsigned long long pairsReading = 0, pairsSkipping = 0;
    for (int step = 0; step < 80; ++step)
    {
        if (step > 0 && step % c.scene.reorderInterval == 0) { reading->reorder(); skipping->reorder(); }
        pairsReading += ir->advance(*reading, fixed, true).pairs;
        const bool read = step % 7 == 0;
        const StepLimits l = is->advance(*skipping, fixed, read);
        if (!read) EXPECT_EQ(l.maxSpeed, 0.0) << "step " << step << ": the limits were read";
        pairsSkipping += l.pairs;
    }
    pairsReading += reading->takeUnreportedPairs();
    pairsSkipping += skipping->takeUnreportedPairs();
    EXPECT_GT(pairsReading, 0u);
    EXPECT_EQ(pairsReading, pairsSkipping);
    ParticleSet a, b;
    reading->download(a);
    skipping->download(b);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_TRUE(sameBits(a.id, b.id));
    EXPECT_TRUE(sameBits(a.x, b.x));
    EXPECT_TRUE(sameBits(a.U, b.U));
    EXPECT_TRUE(sameBits(a.rho, b.rho));
    // The dam break has moved: the comparison is not of a state at rest.
    double maxSpeed = 0;
    for (const rvec& U : a.U) maxSpeed = std::max(maxSpeed, double(std::sqrt(magSqr(U))));
    EXPECT_GT(maxSpeed, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Integrators, FixedTimeStep, ::testing::Values("tvdRK3", "symplectic", "verlet"));
