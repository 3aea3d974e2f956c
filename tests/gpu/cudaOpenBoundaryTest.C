// The inlet's and outlet's exchange on the device (CudaBackend::
// exchangeOpenBoundaries) against the host's (a download, OpenBoundaryBackend's
// exchange, CudaBackend::replaceFluid): both apply OpenBoundaryRule to the
// particles in the same order, and the fluid then goes through the same
// stable sort into cell order, so the two runs must be bit for bit the same.
#include "BackendSelection.H"
#include "CudaBackendFactory.H"
#include "GpuScenes.H"

#include "solver/BackendDecorator.H"
#include "solver/Integrator.H"
#include "solver/OpenBoundaryBackend.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>

using namespace sphFoam;
using namespace sphFoam::gpuTest;

namespace
{
//- The CUDA back end without its own exchange: BackendDecorator does not
//  forward exchangeOpenBoundaries, so OpenBoundaryBackend takes the host path.
class HostExchangeOnly final : public BackendDecorator
{
public:
    explicit HostExchangeOnly(std::unique_ptr<Backend> b) { local_ = std::move(b); }
};

template<class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectDeviceExchangeEqualsHostExchange(const Scene& c, int steps)
{
    if (cudaDeviceCount() == 0) GTEST_SKIP() << "no CUDA device";
    OpenBoundaryBackend device(c.scene, c.fluid, c.boundary, makeCudaBackend);
    OpenBoundaryBackend host(c.scene, c.fluid, c.boundary,
                             [](const SceneParameters& s, const ParticleSet& f, const ParticleSet& b) -> std::unique_ptr<Backend> {
                                 return std::make_unique<HostExchangeOnly>(makeCudaBackend(s, f, b));
                             });
    auto id = Integrator::New("tvdRK3", c.scene.verletEulerInterval);
    auto ih = Integrator::New("tvdRK3", c.scene.verletEulerInterval);
    const double dt = stableTimeStep(device.evaluate(), c.scene.h(), c.scene.cs, c.scene.CFL);
    for (int step = 0; step < steps; ++step)
    {
        device.beginStep();
        host.beginStep();
        id->advance(device, [dt](const StepLimits&) { return dt; });
        ih->advance(host, [dt](const StepLimits&) { return dt; });
    }
    ASSERT_GT(device.rebuilds(), 2);
    EXPECT_EQ(device.rebuilds(), host.rebuilds());
    EXPECT_GT(device.entered(), 0);
    EXPECT_GT(device.left(), 0);
    EXPECT_EQ(device.entered(), host.entered());
    EXPECT_EQ(device.left(), host.left());
    ParticleSet a, b;
    device.download(a);
    host.download(b);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_TRUE(sameBits(a.id, b.id));
    EXPECT_TRUE(sameBits(a.patch, b.patch));
    EXPECT_TRUE(sameBits(a.x, b.x));
    EXPECT_TRUE(sameBits(a.U, b.U));
    EXPECT_TRUE(sameBits(a.rho, b.rho));
    EXPECT_TRUE(sameBits(a.mass, b.mass));
    std::cout << "    " << steps << " steps, " << device.rebuilds() << " rebuilds: " << device.entered()
              << " particles in, " << device.left() << " out, " << a.size() << " now" << std::endl;
}
} // namespace

TEST(CudaOpenBoundary, theBackEndExchangesOnTheDevice)
{
    if (cudaDeviceCount() == 0) GTEST_SKIP() << "no CUDA device";
    // The plain CUDA back end offers the exchange (else the test below would
    // compare the host path with itself), and does what the rule says: with
    // the inlet plane put dx upstream, the buffer's first column (at -dx/2)
    // has crossed: one particle per layer becomes fluid, and its successor
    // comes nb dx upstream with the id + the buffer's size.
    Scene c = inflowChannel2D();
    const std::size_t bufferSize = addInletBuffer(c.scene, c.fluid);
    auto gpu = makeCudaBackend(c.scene, c.fluid, c.boundary);
    OpenBoundaryRule rule;
    rule.hasInlet = rule.hasOutlet = true;
    rule.inletX = c.scene.inlet.x - c.scene.dx;
    rule.shift = bufferColumnsFor(c.scene) * c.scene.dx;
    rule.idStep = std::int64_t(bufferSize);
    rule.outletX = c.scene.outlet.x;
    long entered = -1, left = -1;
    ASSERT_TRUE(gpu->exchangeOpenBoundaries(rule, entered, left));
    const long layers = long(std::floor((c.scene.inlet.zMax - c.scene.inlet.zMin) / c.scene.dx + 1e-9));
    EXPECT_EQ(entered, layers);
    EXPECT_EQ(left, 0);
    ParticleSet after;
    gpu->download(after);
    EXPECT_EQ(after.size(), c.fluid.size() + std::size_t(layers));
    std::size_t fresh = 0, crossed = 0;
    for (std::size_t i = 0; i < after.size(); ++i)
    {
        const bool inflow = after.patch[i] == ParticleSet::inflowPatch;
        if (after.id[i] >= std::int64_t(c.fluid.size()))   // new: only buffer particles, nb dx upstream of column 0
        {
            ++fresh;
            EXPECT_TRUE(inflow);
            EXPECT_NEAR(after.x[i].x, c.scene.inlet.x - (0.5 + bufferColumnsFor(c.scene)) * c.scene.dx, 1e-9);
        }
        else if (!inflow && after.x[i].x < c.scene.inlet.x)
            ++crossed;   // was column 0 of the buffer
    }
    EXPECT_EQ(fresh, std::size_t(layers));
    EXPECT_EQ(crossed, std::size_t(layers));
}

TEST(CudaOpenBoundary, deviceExchangeEqualsHostExchange2D)
{
    expectDeviceExchangeEqualsHostExchange(inflowChannel2D(), 500);
}

TEST(CudaOpenBoundary, deviceExchangeEqualsHostExchange3D)
{
    expectDeviceExchangeEqualsHostExchange(inflowChannel3D(), 200);
}
