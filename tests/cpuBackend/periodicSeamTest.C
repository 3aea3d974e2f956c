// A fully periodic lattice moving uniformly is an exact steady state of W-SPH:
// every particle keeps rho0 and its velocity while the lattice crosses the
// periodic seams, whatever the integrator. (Regression: the TVD-RK3 stages once
// combined a wrapped position with its unwrapped start-of-step value.)
#include "CpuBackendFactory.H"
#include "ParticleSet.H"
#include "solver/Backend.H"
#include "solver/Integrator.H"
#include "case/SceneParameters.H"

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

// A wave across the seams: the same periodic lattice as above, but with a
// density wave along x and a shear wave of u along z on top of the uniform
// drift, so that every pair term is non-zero and a particle's trajectory
// depends on its neighbours across the seam. Run twice: as is, and translated
// by a fraction of the period that is not a whole number of cells (wrapped
// back into the box), so that each particle meets the seams at other times
// and in other cells. Translation invariance: after the run, every particle's
// position (less the translation, nearest image), velocity and density must
// equal those of the seam-free-in-the-same-place run to float rounding of the
// pair sums' order. A third run, translated, has the particles of the column
// at the seam pushed by dx/4 halfway through (a seam that loses track of
// positions): it must fail the same comparison, so the test sees a position error.
namespace
{
struct Wave
{
    double L = 1.2;
    rvec U0;
    double k() const { return 2 * M_PI / L; }
    double rho(double rho0, const dvec& x) const { return rho0 * (1 + 0.01 * std::sin(k() * x.x)); }
    rvec U(const dvec& x) const { return U0 + rvec(real(0.05 * std::sin(k() * x.z)), 0, 0); }
};

//- The lattice with the wave, every particle translated by `shift` (wrapped).
ParticleSet waveLattice(const SceneParameters& s, const Wave& w, const dvec& shift)
{
    ParticleSet f = lattice(s, w.U0);
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        const dvec x0 = f.x[i];
        f.rho[i] = real(w.rho(s.rho0, x0));
        f.U[i] = w.U(x0);
        dvec x = x0 + shift;
        for (int a = 0; a < 3; ++a)
            if (s.periodic[a]) x[a] -= w.L * std::floor(x[a] / w.L);
        f.x[i] = x;
    }
    return f;
}

struct Final
{
    std::vector<dvec> x;   //!< by id
    std::vector<rvec> U;
    std::vector<real> rho;
};

Final runWave(const SceneParameters& s, const Wave& w, const dvec& shift, int steps, bool pushSeamColumn)
{
    auto backend = makeCpuBackend(s, waveLattice(s, w, shift), ParticleSet("boundary"));
    auto integ = Integrator::New(s.integrator);
    // Verlet at half the step: its leapfrog part grows on this wave at 2e-3 s
    // (cs dt / h = 0.31), which would compare two blow-ups, not two seams.
    const double dt = s.integrator == "verlet" ? 1e-3 : 2e-3;
    for (int step = 0; step < steps; ++step)
    {
        if (step % 20 == 0) backend->reorder();
        if (pushSeamColumn && step == steps / 2)
        {
            ParticleSet now;
            backend->download(now);
            for (std::size_t i = 0; i < now.size(); ++i)
                if (now.x[i].x < s.dx) now.x[i].z += 0.25 * s.dx;
            backend->upload(now);
        }
        integ->advance(*backend, [dt](const StepLimits&) { return dt; });
    }
    ParticleSet out;
    backend->download(out);
    EXPECT_EQ(backend->countOutside(), 0u);
    Final r;
    r.x.resize(out.size());
    r.U.resize(out.size());
    r.rho.resize(out.size());
    for (std::size_t i = 0; i < out.size(); ++i)
    {
        const auto id = std::size_t(out.id[i]);
        r.x[id] = out.x[i];
        r.U[id] = out.U[i];
        r.rho[id] = out.rho[i];
    }
    return r;
}

struct Difference
{
    double x = 0, U = 0, rho = 0;   //!< max over particles: |dx| / dx, |dU| / max|U|, |drho| / rho0
};

Difference compare(const SceneParameters& s, const Wave& w, const Final& a, const Final& b, const dvec& shift)
{
    Difference d;
    for (std::size_t i = 0; i < a.x.size(); ++i)
    {
        dvec e = b.x[i] - shift - a.x[i];
        for (int c = 0; c < 3; ++c)
            if (s.periodic[c]) e[c] -= w.L * std::round(e[c] / w.L);
        d.x = std::max(d.x, std::sqrt(magSqr(e)) / s.dx);
        d.U = std::max(d.U, double(std::sqrt(magSqr(b.U[i] - a.U[i]))) / 1.6);
        d.rho = std::max(d.rho, std::abs(double(b.rho[i]) - double(a.rho[i])) / s.rho0);
    }
    return d;
}
} // namespace

class PeriodicSeamWave : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(PeriodicSeamWave, trajectoriesDoNotSeeTheSeam)
{
    const auto [integrator, dimension] = GetParam();
    // Wendland C2 (it goes to zero at its support, hdx 1.3: 2.6 dx): the
    // truncated Gaussian jumps by e^-9 at its cut, so a lattice pair at exactly
    // 3 h, in or out by round-off in one run and not the other, would differ by
    // ~1e-4 relative for a reason that is not the seam.
    SceneParameters s = periodicScene(integrator, dimension);
    s.kernel = "wendlandC2";
    s.hdx = 1.3;
    Wave w;
    w.U0 = rvec(real(1.3), real(dimension == 3 ? 0.7 : 0.0), real(-0.9));
    // 0.43 and 0.61 periods (5.16 and 7.32 dx): not whole cells for any cell size.
    const dvec shift(0.43 * w.L, dimension == 3 ? 0.29 * w.L : 0.0, 0.61 * w.L);
    const int steps = dimension == 3 ? 200 : 600;   // 0.52 m and 1.56 m of drift along x
    const Final ref = runWave(s, w, dvec(0, 0, 0), steps, false);
    const Final moved = runWave(s, w, shift, steps, false);
    const Final pushed = runWave(s, w, shift, steps, true);
    const Difference d = compare(s, w, ref, moved, shift), bad = compare(s, w, ref, pushed, shift);
    std::cout << "[ figures ] seam, " << integrator << " " << dimension << "-D, " << steps
              << " steps: translated run against the reference: max |dx| " << d.x << " dx, |dU| " << d.U
              << " of max|U|, |drho| " << d.rho << " rho0; with the seam column pushed dx/4: " << bad.x << " dx, "
              << bad.U << ", " << bad.rho << std::endl;
    // Float rounding of pair sums taken in another order (~1e-7 relative per
    // evaluation) grows slowly on this smooth flow: measured at most 8.4e-6 dx,
    // 9.2e-6 of max|U| and 3.7e-6 rho0 over the six cases; the bounds are
    // 5-12 times that, and 2,500 times below the pushed column's position error.
    EXPECT_LT(d.x, 1e-4);
    EXPECT_LT(d.U, 1e-4);
    EXPECT_LT(d.rho, 2e-5);
    EXPECT_GT(bad.x, 1e-2) << "the comparison must see a position error at the seam";
}

INSTANTIATE_TEST_SUITE_P(Integrators, PeriodicSeamWave,
    ::testing::Combine(::testing::Values("tvdRK3", "symplectic", "verlet"), ::testing::Values(2, 3)));
