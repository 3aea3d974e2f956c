// Restarts on the CUDA back end, byte for byte (the option matrix's `backend
// cuda` column): every integrator on a small dam break (Verlet's previous
// velocity and density go through the time folder, Uprev and rhoPrev, and back
// into the device by id), and the inflow channel, whose inlet rebuilds on the
// device (exchangeOpenBoundaries) and restarts its schedule from a write.
// The GPU's sums run in a fixed order (gather, stable sort), so a run and its
// restart on one card give the same bits.
#include "CudaBackendFactory.H"

#include "../validation/RestartComparison.H"

#include <gtest/gtest.h>

#include <string>

using namespace sphFoam;
using test::CaseRunner;

namespace
{
class CudaRestart : public ::testing::TestWithParam<const char*> {};

std::string integratorName(const ::testing::TestParamInfo<const char*>& i) { return i.param; }
} // namespace

TEST_P(CudaRestart, damBreakBitForBit)
{
    if (cudaDeviceCount() == 0) GTEST_SKIP() << "no CUDA device";
    const std::string integrator = GetParam();
    test::expectRestartBitForBit("damBreak/damBreak2D", "cudaRestart-" + integrator, "0.1", "0.2",
        [&](const CaseRunner& c) {
            c.setEntry("system/blockParticlesDict", "dx", "0.05");
            c.setEntry("system/blockParticlesDict", "dxc", "0.02");
            c.setEntry("constant/boundaryProperties", "    r0", "0.05");
            c.setEntry("system/sphSchemes", "integrator", integrator);
        },
        "-backend cuda");
}

TEST_P(CudaRestart, inflowChannelBitForBit)
{
    if (cudaDeviceCount() == 0) GTEST_SKIP() << "no CUDA device";
    const std::string integrator = GetParam();
    test::expectRestartBitForBit("openChannel/inflowChannel2D", "cudaRestartInflow-" + integrator, "0.1", "0.2",
        [&](const CaseRunner& c) { c.setEntry("system/sphSchemes", "integrator", integrator); }, "-backend cuda");
}

INSTANTIATE_TEST_SUITE_P(Integrators, CudaRestart, ::testing::Values("tvdRK3", "symplectic", "verlet"), integratorName);
