// Per-particle update rules of the time integrators, written once for both back
// ends. The state of a fluid particle is (x, v, rho); its rates (v, a, drho) come
// from the force evaluation. The host-side drivers (solver/Integrator.H) decide
// which rule runs when (an UpdateStep, UpdateStep.H, names it); the back ends
// run it over every fluid particle (backends/common/BackendUpdates.H: the rule
// structs at the end of this file, one loop a back end).
#pragma once

#include "primitives/Vec3.H"

namespace sphFoam
{
//- Shu-Osher TVD-RK3 stage: y <- (1 - c) y0 + c (y + dt F(y)), written as
//  y0 + c (y + dt F - y0) so that the two weights sum to one exactly in float
//  (rounding 1/3 and 2/3 separately grew v and rho by 3e-8 a step).
//  Stages c: 1, 1/4, 2/3.
SPH_HD void rk3Stage(dvec& x, rvec& v, real& rho, const dvec& x0, const rvec& v0, real rho0,
                     const rvec& a, real drho, double c, double dt)
{
    x = x0 + (x + dvec(v) * dt - x0) * c;
    const real rc = real(c), rdt = real(dt);
    v = v0 + rc * (v + rdt * a - v0);
    rho = rho0 + rc * (rho + rdt * drho - rho0);
}

//- Symplectic position-Verlet predictor (DualSPHysics' "symplectic"): half step from y0.
SPH_HD void symplecticPredict(dvec& x, rvec& v, real& rho, const dvec& x0, const rvec& v0, real rho0,
                              const rvec& a, real drho, double dt)
{
    const double h = 0.5 * dt;
    x = x0 + dvec(v0) * h;
    v = v0 + real(h) * a;
    rho = rho0 + real(h) * drho;
}

//- Symplectic corrector from the half-step rates; density by the implicit
//  midpoint form rho = rho0 (2 - eps)/(2 + eps), eps = -drho/rho dt.
SPH_HD void symplecticCorrect(dvec& x, rvec& v, real& rho, const dvec& x0, const rvec& v0, real rho0,
                              const rvec& a, real drho, double dt)
{
    const rvec vNew = v0 + real(dt) * a;
    x = x0 + dvec(v0 + vNew) * (0.5 * dt);
    const real eps = -drho / rho * real(dt);
    rho = rho0 * (real(2) - eps) / (real(2) + eps);
    v = vNew;
}

//- Verlet (Verlet 1967, as DualSPHysics): y0 holds the previous step's state.
//  v^{n+1} = v^{n-1} + 2 dt a^n, x^{n+1} = x^n + dt v^n + dt^2/2 a^n, rho likewise;
//  every few steps an Euler step (euler = true) decouples the two sequences.
//  On return y0 holds the old y (the new "previous").
SPH_HD void verletStep(dvec& x, rvec& v, real& rho, dvec& x0, rvec& v0, real& rho0,
                       const rvec& a, real drho, double dt, bool euler)
{
    const rvec vOld = v;
    const real rhoOld = rho;
    x0 = x;
    x = x + dvec(v) * dt + dvec(a) * (0.5 * dt * dt);
    if (euler)
    {
        v = v + real(dt) * a;
        rho = rho + real(dt) * drho;
    }
    else
    {
        v = v0 + real(2 * dt) * a;
        rho = rho0 + real(2 * dt) * drho;
    }
    v0 = vOld;
    rho0 = rhoOld;
}

//- The rules as values for a back end's one update loop: each applies its rule
//  to one particle's state (x, v, rho), start-of-step (or previous) state (x0,
//  v0, rho0) and rates (a, drho).
struct Rk3Rule
{
    double c, dt;
    SPH_HD void operator()(dvec& x, rvec& v, real& rho, dvec& x0, rvec& v0, real& rho0, const rvec& a, real drho) const
    {
        rk3Stage(x, v, rho, x0, v0, rho0, a, drho, c, dt);
    }
};

struct SymplecticPredictRule
{
    double dt;
    SPH_HD void operator()(dvec& x, rvec& v, real& rho, dvec& x0, rvec& v0, real& rho0, const rvec& a, real drho) const
    {
        symplecticPredict(x, v, rho, x0, v0, rho0, a, drho, dt);
    }
};

struct SymplecticCorrectRule
{
    double dt;
    SPH_HD void operator()(dvec& x, rvec& v, real& rho, dvec& x0, rvec& v0, real& rho0, const rvec& a, real drho) const
    {
        symplecticCorrect(x, v, rho, x0, v0, rho0, a, drho, dt);
    }
};

struct VerletRule
{
    double dt;
    bool euler;
    SPH_HD void operator()(dvec& x, rvec& v, real& rho, dvec& x0, rvec& v0, real& rho0, const rvec& a, real drho) const
    {
        verletStep(x, v, rho, x0, v0, rho0, a, drho, dt, euler);
    }
};
} // namespace sphFoam
