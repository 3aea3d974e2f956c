// A fully periodic lattice moving uniformly is an exact steady state of W-SPH:
// every particle keeps rho0 and its velocity while the lattice crosses the
// periodic seams, whatever the integrator. (Regression: the TVD-RK3 stages once
// combined a wrapped position with its unwrapped start-of-step value.)
#include "CpuBackendFactory.H"
#include "ParticleSet.H"
#include "solver/Backend.H"
#include "solver/Integrator.H"
#include "solver/SceneParameters.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphFoam;

namespace
{
SceneParameters periodicScene(const std::string& integrator, int dimension)
{
    SceneParameters s;
    s.dimension = dimension;
    s.dx = 0.1;
    s.dxc = 0.04;
    s.lower = dvec(0, 0, 0);
    s.upper = dvec(1.2, dimension == 3 ? 1.2 : 0.0, 1.2);
    s.periodic = {true, dimension == 3, true};
    s.integrator = integrator;
    s.rho0 = 1000;
    s.cs = 20;
    s.g = dvec(0, 0, 0);
    s.alpha = 0.1;
    s.densityDiffusion = "fourtakas";
    return s;
}

ParticleSet lattice(const SceneParameters& s, const rvec& U)
{
    ParticleSet f("fluid");
    const int n = 12;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < (s.dimension == 3 ? n : 1); ++j)
            for (int i = 0; i < n; ++i)
            {
                Particle q;
                q.x = dvec((i + 0.5) * s.dx, s.dimension == 3 ? (j + 0.5) * s.dx : 0.0, (k + 0.5) * s.dx);
                q.U = U;
                q.rho = real(s.rho0);
                q.mass = real(s.rho0 * std::pow(s.dx, s.dimension));
                q.id = std::int64_t(f.size());
                f.push_back(q);
            }
    return f;
}
} // namespace

class PeriodicSeam : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(PeriodicSeam, uniformFlowStaysUniform)
{
    const auto [integrator, dimension] = GetParam();
    const SceneParameters s = periodicScene(integrator, dimension);
    const rvec U(real(1.3), real(dimension == 3 ? 0.7 : 0.0), real(-0.9));
    auto backend = makeCpuBackend(s, lattice(s, U), ParticleSet("boundary"));
    auto integ = Integrator::New(integrator);
    const double dt = 2e-3;
    // 600 steps: the lattice moves 1.56 m along x, more than one period.
    for (int step = 0; step < 600; ++step)
    {
        if (step % 20 == 0) backend->reorder();
        integ->advance(*backend, [dt](const StepLimits&) { return dt; });
    }
    ParticleSet out;
    backend->download(out);
    double maxRho = 0, maxU = 0;
    for (std::size_t i = 0; i < out.size(); ++i)
    {
        maxRho = std::max(maxRho, std::abs(double(out.rho[i]) - s.rho0));
        maxU = std::max(maxU, double(std::sqrt(magSqr(out.U[i] - U))));
    }
    // Float rounding of the pair sums (~1e-7 relative per step, unbiased) stays far
    // below these bounds; the seam bug gave density errors of order 10 %.
    EXPECT_LT(maxRho, 0.05) << "density deviation (kg/m^3)";
    EXPECT_LT(maxU, 1e-3) << "velocity deviation (m/s)";
    EXPECT_EQ(backend->countOutside(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Integrators, PeriodicSeam,
    ::testing::Combine(::testing::Values("tvdRK3", "symplectic", "verlet"), ::testing::Values(2, 3)));
