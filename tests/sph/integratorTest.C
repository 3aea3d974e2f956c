// Time integrators through the same stepping code as the solver: the drivers of
// solver/Integrator.H over a test back end whose update() maps the step to the
// per-particle rules of sph/integrators/ParticleUpdates.H (visitRule) as the
// back ends do, and whose evaluate() is an ODE with a known solution:
//   a = -omega^2 (x - c)   (a harmonic oscillator per particle, on each axis)
//   drho/dt = -k rho
// Orders measured at fixed dt over a fixed span: TVD-RK3 third, symplectic
// second; Verlet converges.
#include "solver/Integrator.H"
#include "sph/integrators/UpdateStep.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace sphFoam;

namespace
{
struct OdeParticle
{
    double omega, k;
    dvec centre, x0;   // initial position
    rvec v0;           // initial velocity (in real, as the back ends store it)
    real rho0;
};

//- A handful of particles, spread over a large box as in a channel run (the
//  positions are double; the centres far from the origin check that nothing in
//  the rules rounds positions to real).
std::vector<OdeParticle> particles()
{
    return {
        {1.0, 1.2, dvec(0, 0, 0), dvec(0.7, -0.2, 0.4), rvec(real(0.3), real(0.5), real(-0.6)), real(1000)},
        {0.7, 0.6, dvec(1500.0, 0, 2.0), dvec(1500.5, 0.3, 1.6), rvec(real(-0.4), real(0.1), real(0.2)), real(1003.5)},
        {0.8, 1.0, dvec(-37.25, 12.0, 0.5), dvec(-36.65, 12.2, 1.3), rvec(real(0.0), real(-0.3), real(0.45)), real(998.2)},
    };
}

class OdeBackend final : public Backend
{
public:
    explicit OdeBackend(const std::vector<OdeParticle>& p) : p_(p)
    {
        const std::size_t n = p.size();
        x_.resize(n); v_.resize(n); rho_.resize(n);
        x0_.resize(n); v0_.resize(n); rho0_.resize(n);
        acc_.resize(n); drho_.resize(n);
        for (std::size_t i = 0; i < n; ++i) { x_[i] = p[i].x0; v_[i] = p[i].v0; rho_[i] = p[i].rho0; }
    }

    std::string name() const override { return "ode"; }

    StepLimits evaluate() override
    {
        ++evaluations;
        StepLimits l;
        for (std::size_t i = 0; i < p_.size(); ++i)
        {
            const double w2 = p_[i].omega * p_[i].omega;
            acc_[i] = rvec((x_[i] - p_[i].centre) * (-w2));
            drho_[i] = real(-p_[i].k) * rho_[i];
            l.maxAcc = std::max(l.maxAcc, std::sqrt(double(magSqr(acc_[i]))));
            l.maxSpeed = std::max(l.maxSpeed, std::sqrt(double(magSqr(v_[i]))));
            ++l.pairs;
        }
        return l;
    }

    //- The step's rule struct (visitRule, as the back ends use it) over
    //  every particle; nothing here is periodic.
    void update(const UpdateStep& step) override
    {
        visitRule(step, [&](const auto& rule)
        {
            for (std::size_t i = 0; i < p_.size(); ++i)
                rule(x_[i], v_[i], rho_[i], x0_[i], v0_[i], rho0_[i], acc_[i], drho_[i]);
        });
    }

    void scaleVelocity(double f) override { for (auto& v : v_) v *= real(f); }
    void reorder() override {}
    void download(ParticleSet&) override {}
    std::size_t countOutside() const override { return 0; }

    const std::vector<dvec>& x() const { return x_; }
    const std::vector<rvec>& v() const { return v_; }
    const std::vector<real>& rho() const { return rho_; }

    long evaluations = 0;

private:
    std::vector<OdeParticle> p_;
    std::vector<dvec> x_, x0_;
    std::vector<rvec> v_, v0_, acc_;
    std::vector<real> rho_, rho0_, drho_;
};

//- Errors at time t against the exact solution, each normalised by its scale:
//  position by the amplitude A, velocity by omega A, density by rho(t).
struct Errors
{
    double x = 0, v = 0, rho = 0;
};

Errors errors(const OdeBackend& b, const std::vector<OdeParticle>& p, double t)
{
    Errors e;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double w = p[i].omega, c = std::cos(w * t), s = std::sin(w * t);
        for (int d = 0; d < 3; ++d)
        {
            const double X = p[i].x0[d] - p[i].centre[d], V = p[i].v0[d];
            const double A = std::sqrt(X * X + V * V / (w * w));
            if (A == 0) continue;
            const double xe = p[i].centre[d] + X * c + V / w * s;
            const double ve = -X * w * s + V * c;
            e.x = std::max(e.x, std::abs(b.x()[i][d] - xe) / A);
            e.v = std::max(e.v, std::abs(double(b.v()[i][d]) - ve) / (w * A));
        }
        const double rhoe = double(p[i].rho0) * std::exp(-p[i].k * t);
        e.rho = std::max(e.rho, std::abs(double(b.rho()[i]) - rhoe) / rhoe);
    }
    return e;
}

Errors run(Integrator& integ, double dt, double span, long* evaluations = nullptr)
{
    const std::vector<OdeParticle> p = particles();
    OdeBackend b(p);
    const long n = std::lround(span / dt);
    const Integrator::ChooseDt fixed = [dt](const StepLimits&) { return dt; };
    for (long i = 0; i < n; ++i) integ.advance(b, fixed);
    if (evaluations) *evaluations = b.evaluations;
    return errors(b, p, n * dt);
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

void report(const char* what, const std::vector<double>& dts, const std::vector<Errors>& e)
{
    for (std::size_t i = 0; i < dts.size(); ++i)
    {
        std::printf("[ %s ] dt=%-7g err x %.3e v %.3e rho %.3e", what, dts[i], e[i].x, e[i].v, e[i].rho);
        if (i > 0)
            std::printf("   order x %.3f v %.3f rho %.3f", order(e[i - 1].x, e[i].x), order(e[i - 1].v, e[i].v),
                        order(e[i - 1].rho, e[i].rho));
        std::printf("\n");
    }
}
} // namespace

// One RK3 step on the linear ODE equals the cubic Taylor polynomial of its
// propagator (what Shu-Osher's stages give for a linear system):
//   x1 = c + X (1 - z^2/2) + V dt (1 - z^2/6),  v1 = V (1 - z^2/2) - w^2 X dt (1 - z^2/6),
//   rho1 = rho0 (1 - k dt + (k dt)^2/2 - (k dt)^3/6),   z = w dt, X = x0 - c.
// Float velocities and densities: relative 1e-6.
TEST(Integrators, rk3OneStepIsCubicTaylor)
{
    const std::vector<OdeParticle> p = particles();
    OdeBackend b(p);
    TvdRK3Integrator rk3;
    const double dt = 0.3;
    rk3.advance(b, [dt](const StepLimits&) { return dt; });
    EXPECT_EQ(b.evaluations, 3);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double w = p[i].omega, z = w * dt, kdt = p[i].k * dt;
        for (int d = 0; d < 3; ++d)
        {
            const double X = p[i].x0[d] - p[i].centre[d], V = p[i].v0[d];
            const double x1 = p[i].centre[d] + X * (1 - z * z / 2) + V * dt * (1 - z * z / 6);
            const double v1 = V * (1 - z * z / 2) - w * w * X * dt * (1 - z * z / 6);
            EXPECT_NEAR(b.x()[i][d], x1, 1e-6) << "i=" << i << " d=" << d;
            EXPECT_NEAR(b.v()[i][d], v1, 1e-6) << "i=" << i << " d=" << d;
        }
        const double rho1 = p[i].rho0 * (1 - kdt + kdt * kdt / 2 - kdt * kdt * kdt / 6);
        EXPECT_NEAR(b.rho()[i], rho1, 1e-6 * rho1);
    }
}

// Each driver costs the force evaluations it declares.
TEST(Integrators, evaluationsPerStep)
{
    for (const char* name : {"tvdRK3", "symplectic", "verlet"})
    {
        const auto integ = Integrator::New(name);
        long evals = 0;
        run(*integ, 0.1, 1.0, &evals);
        EXPECT_EQ(evals, 10L * integ->evaluationsPerStep()) << name;
    }
}

// TVD-RK3, third order. omega dt and k dt from 0.4 (0.48) down to 0.05 (0.06)
// over a span of 4: the errors run from ~1e-2 down to ~2e-5. The float rounding
// of velocities and densities is ~6e-8 a stage; in float builds the stage
// weights real(1/3) + real(2/3) = 1 + 3e-8 add a bias of ~3e-8 a step (see
// rk3NoSecularDrift below), ~2.4e-6 over the 80 finest steps: 5-10 % of the
// finest errors, which lifts the last observed order by <~0.1 (measured orders
// x 3.04 3.04 3.11, v 3.00 3.02 3.08, rho 3.26 3.14 3.14; with the weights
// summing to 1: x 3.04 3.04 3.03, v 3.00 3.02 2.99, rho 3.26 3.13 3.05, the
// exact-arithmetic values). The truncation dominates on every level. Asserted on
// all three quantities: position (double, integrating float velocities),
// velocity and density (float).
TEST(Integrators, tvdRK3IsThirdOrder)
{
    const std::vector<double> dts = {0.4, 0.2, 0.1, 0.05};
    const double span = 4.0;
    std::vector<Errors> e;
    for (double dt : dts)
    {
        TvdRK3Integrator rk3;
        e.push_back(run(rk3, dt, span));
    }
    report("tvdRK3", dts, e);
    for (std::size_t i = 1; i < dts.size(); ++i)
    {
        EXPECT_GT(e[i].x, 1e-6) << "error must stay above float rounding for the order to mean anything";
        EXPECT_GE(order(e[i - 1].x, e[i].x), 2.7) << "position, dt=" << dts[i];
        EXPECT_LE(order(e[i - 1].x, e[i].x), 3.3) << "position, dt=" << dts[i];
        EXPECT_GE(order(e[i - 1].v, e[i].v), 2.7) << "velocity, dt=" << dts[i];
        EXPECT_LE(order(e[i - 1].v, e[i].v), 3.3) << "velocity, dt=" << dts[i];
        EXPECT_GE(order(e[i - 1].rho, e[i].rho), 2.7) << "density, dt=" << dts[i];
        EXPECT_LE(order(e[i - 1].rho, e[i].rho), 3.3) << "density, dt=" << dts[i];
    }
}

// Symplectic predictor-corrector, second order (errors ~1e-2 .. 1e-4).
TEST(Integrators, symplecticIsSecondOrder)
{
    const std::vector<double> dts = {0.2, 0.1, 0.05, 0.025};
    const double span = 4.0;
    std::vector<Errors> e;
    for (double dt : dts)
    {
        SymplecticIntegrator sym;
        e.push_back(run(sym, dt, span));
    }
    report("symplectic", dts, e);
    for (std::size_t i = 1; i < dts.size(); ++i)
    {
        EXPECT_GE(order(e[i - 1].x, e[i].x), 1.8) << "position, dt=" << dts[i];
        EXPECT_LE(order(e[i - 1].x, e[i].x), 2.2) << "position, dt=" << dts[i];
        EXPECT_GE(order(e[i - 1].v, e[i].v), 1.8) << "velocity, dt=" << dts[i];
        EXPECT_LE(order(e[i - 1].v, e[i].v), 2.2) << "velocity, dt=" << dts[i];
        EXPECT_GE(order(e[i - 1].rho, e[i].rho), 1.8) << "density, dt=" << dts[i];
        EXPECT_LE(order(e[i - 1].rho, e[i].rho), 2.2) << "density, dt=" << dts[i];
    }
}

// Symplectic: no secular drift of the oscillator's energy over 100 periods
// (omega dt = 0.1: the modified-energy oscillation is ~(omega dt)^2/4 = 2.5e-3),
// where a dissipative scheme of the same cost would lose it steadily.
TEST(Integrators, symplecticKeepsEnergy)
{
    const std::vector<OdeParticle> p = particles();
    OdeBackend b(p);
    SymplecticIntegrator sym;
    const double dt = 0.1;
    const double w = p[0].omega;
    auto energy = [&]() {
        const dvec X = b.x()[0] - p[0].centre;
        const dvec V(b.v()[0]);
        return 0.5 * magSqr(V) + 0.5 * w * w * magSqr(X);
    };
    const double E0 = energy();
    double worst = 0;
    const long steps = std::lround(100 * 2 * 3.14159265358979 / (w * dt));
    for (long i = 0; i < steps; ++i)
    {
        sym.advance(b, [dt](const StepLimits&) { return dt; });
        worst = std::max(worst, std::abs(energy() / E0 - 1));
    }
    EXPECT_LT(worst, 5e-3);
    EXPECT_GT(worst, 1e-5);   // the scheme is not exact: the bound is the modified energy's, not rounding's
}

// Verlet (with its Euler step every 40 steps) converges: the error falls as dt
// is halved, and by at least a factor 4 over the three halvings.
TEST(Integrators, verletConverges)
{
    const std::vector<double> dts = {0.1, 0.05, 0.025, 0.0125};
    const double span = 4.0;
    std::vector<Errors> e;
    for (double dt : dts)
    {
        VerletIntegrator verlet(40);
        e.push_back(run(verlet, dt, span));
    }
    report("verlet", dts, e);
    for (std::size_t i = 1; i < dts.size(); ++i)
    {
        EXPECT_LT(e[i].x, e[i - 1].x) << "position, dt=" << dts[i];
        EXPECT_LT(e[i].v, e[i - 1].v) << "velocity, dt=" << dts[i];
        EXPECT_LT(e[i].rho, e[i - 1].rho) << "density, dt=" << dts[i];
    }
    // Second order in its range: the leapfrog sequences are second order, and
    // the Euler step every 40 steps adds (span / 40 dt) dt^2 ~ dt / 40, below
    // the leapfrog's error at these steps (measured orders of the last halving:
    // x 1.94, v 2.00, rho 3.0: the leapfrog's parasitic mode on the decaying
    // density is still being damped out). A first-order method gives ~1.
    const std::size_t last = dts.size() - 1;
    EXPECT_GT(order(e[last - 1].x, e[last].x), 1.8);
    EXPECT_GT(order(e[last - 1].v, e[last].v), 1.8);
    EXPECT_GT(order(e[last - 1].rho, e[last].rho), 1.8);
}

// A state with zero rates stays put under every driver. (At rest the RK3 weight
// bias of rk3NoSecularDrift is below half an ulp of rho and rounds away; it
// shows only on a changing state.)
TEST(Integrators, restStateStaysAtRest)
{
    std::vector<OdeParticle> p = particles();
    for (OdeParticle& q : p) { q.omega = 0; q.v0 = rvec(); q.k = 0; }
    for (const char* name : {"tvdRK3", "symplectic", "verlet"})
    {
        OdeBackend b(p);
        const auto integ = Integrator::New(name);
        for (int i = 0; i < 2000; ++i) integ->advance(b, [](const StepLimits&) { return 1e-3; });
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            for (int d = 0; d < 3; ++d)
            {
                // double positions: the stage weights (3/4, 1/4; 1/3, 2/3) round in the last bit
                EXPECT_NEAR(b.x()[i][d], p[i].x0[d], 1e-12 * (1 + std::abs(p[i].x0[d]))) << name;
                EXPECT_EQ(b.v()[i][d], real(0)) << name;
            }
            // density: at most a few float ulps (1e-6 relative) after 2000 steps
            EXPECT_NEAR(b.rho()[i], p[i].rho0, 1e-6 * p[i].rho0) << name;
        }
    }
}

// A long run at a small step (omega dt = 2e-4, 1e5 steps, truncation ~1e-13):
// what remains is rounding. Unbiased float rounding random-walks to ~1e-4
// (measured with the stage weights made to sum to 1, rc0 = 1 - rc1: x 6.7e-5,
// v 9.5e-5, rho 2.6e-5); the bound is 3e-4. The biased weights give 1.5e-3
// (x, v) and 4e-3 (rho): the bug this test caught, fixed by writing the stage as
// y0 + c (y + dt F - y0).
TEST(Integrators, rk3NoSecularDrift)
{
    std::vector<OdeParticle> p = particles();
    for (OdeParticle& q : p) q.k = 0.05;   // rho changes every step (no exact-representable rest)
    OdeBackend b(p);
    TvdRK3Integrator rk3;
    const double dt = 2e-4;
    const long steps = 100000;
    for (long i = 0; i < steps; ++i) rk3.advance(b, [dt](const StepLimits&) { return dt; });
    const Errors e = errors(b, p, steps * dt);
    std::printf("[ tvdRK3 drift ] after %ld steps: err x %.3e v %.3e rho %.3e\n", steps, e.x, e.v, e.rho);
    EXPECT_LT(e.v, 3e-4);
    EXPECT_LT(e.x, 3e-4);
    EXPECT_LT(e.rho, 3e-4);
}
