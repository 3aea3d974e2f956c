// The laminar viscosity (Morris et al. 1997) in a whole run: a shear wave
// u_x = U sin(k z) in a periodic square (2-D, no gravity, no walls) decays as
// exp(-nu k^2 t), the transient Couette solution of the Navier-Stokes equations.
// The CPU back end steps it with TVD-RK3 at a fixed dt (20 particles a
// wavelength). The decay rate of the mode's amplitude is within 5 % of nu k^2
// (measured: -2.3 % Gaussian h = dx, which is the kernel smoothing's own
// factor W^(k) - 1 = -2.4 % at k h = 0.31; -3.6 % Wendland C4 h = 1.5 dx), and
// proportional to nu (two viscosities: the same relative error to 0.5 %); the
// artificial viscosity at alpha = 0 keeps the wave (no physical viscosity in it).
#include "CpuBackendFactory.H"
#include "ParticleSet.H"

#include "solver/Backend.H"
#include "solver/Integrator.H"
#include "case/SceneParameters.H"
#include "sph/timeStep/TimeStepLimits.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace sphFoam;

namespace
{
constexpr double pi = 3.14159265358979323846;

struct Wave
{
    SceneParameters s;
    ParticleSet fluid{"fluid"};
};

Wave shearWave(const std::string& viscosity, double nu, const std::string& kernel, double hdx)
{
    Wave w;
    SceneParameters& s = w.s;
    const int n = 20;
    s.dimension = 2;
    s.dx = s.dxc = 1.0 / n;
    s.lower = dvec(0, 0, 0);
    s.upper = dvec(1, 0, 1);
    s.periodic = {true, false, true};
    s.kernel = kernel;
    s.hdx = hdx;
    s.viscosity = viscosity;
    s.nu = nu;
    s.alpha = 0;
    s.rho0 = 1000;
    s.cs = 1;   // 100 x the wave's speed: density changes ~1e-4
    s.g = dvec(0, 0, 0);
    const double U = 0.01, k = 2 * pi;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            Particle p;
            p.x = dvec((i + 0.5) * s.dx, 0, (j + 0.5) * s.dx);
            p.U = rvec(real(U * std::sin(k * p.x.z)), 0, 0);
            p.rho = real(s.rho0);
            p.mass = real(s.rho0 * s.dx * s.dx);
            p.id = std::int64_t(w.fluid.size());
            w.fluid.push_back(p);
        }
    return w;
}

//- 2/N sum u_x sin(k z): the mode's amplitude.
double amplitude(const ParticleSet& f)
{
    double a = 0;
    for (std::size_t i = 0; i < f.size(); ++i) a += double(f.U[i].x) * std::sin(2 * pi * f.x[i].z);
    return 2 * a / double(f.size());
}

//- The measured decay rate over t = 0 .. T.
double decayRate(const Wave& w, double T)
{
    auto b = makeCpuBackend(w.s, w.fluid, ParticleSet("boundary"));
    const double dt = std::min(0.2 * w.s.h() / w.s.cs, w.s.modelTimeStep());
    const int steps = int(std::round(T / dt));
    auto integ = Integrator::New("tvdRK3");
    const auto fixed = [dt](const StepLimits&) { return dt; };
    ParticleSet f;
    b->download(f);
    const double a0 = amplitude(f);
    for (int step = 0; step < steps; ++step)
    {
        if (step > 0 && step % 20 == 0) b->reorder();
        integ->advance(*b, fixed);
    }
    b->download(f);
    return -std::log(amplitude(f) / a0) / (steps * dt);
}
} // namespace

TEST(ShearWave, laminarViscosityDecaysAsNuK2)
{
    const double k2 = 4 * pi * pi;
    for (const char* kernel : {"wendlandC4", "gaussian"})
    {
        double relative[2];
        int c = 0;
        for (double nu : {0.01, 0.005})
        {
            const double hdx = std::string(kernel) == "gaussian" ? 1.0 : 1.5;
            const double rate = decayRate(shearWave("laminar", nu, kernel, hdx), 1.0);
            relative[c++] = rate / (nu * k2) - 1;
            std::printf("[shear wave] %s h/dx %.1f nu %.3g: decay rate %.5f 1/s, nu k^2 %.5f (%+.2f %%)\n", kernel,
                        hdx, nu, rate, nu * k2, 100 * (rate / (nu * k2) - 1));
            EXPECT_NEAR(rate, nu * k2, 0.05 * nu * k2) << kernel << ", nu " << nu;
        }
        EXPECT_NEAR(relative[0], relative[1], 0.005) << kernel << ": the decay rate is not proportional to nu";
    }
}

TEST(ShearWave, artificialViscosityAtAlphaZeroKeepsTheWave)
{
    const double rate = decayRate(shearWave("artificial", 0, "wendlandC4", 1.5), 1.0);
    EXPECT_LT(std::abs(rate), 0.01 * 0.01 * 4 * pi * pi) << "decay rate " << rate;
}
