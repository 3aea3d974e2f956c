// The physics of one fluid-fluid pair, HOOMD-evaluator style: a small struct of
// constants, one method that adds the pair's contribution to A's accumulators.
// Composes the kernel, the viscosity model and the density diffusion chosen
// by the case (template parameters: a term that is off compiles out).
//
// Equations (physics.md):
//   (1) d rho_A/dt = sum_B m_B v_AB . grad_A W_AB   (+ density diffusion)
//   (2) dv_A/dt    = -sum_B m_B (P_A + P_B + Pi_AB) grad_A W_AB,  P = p/rho^2
// Per-particle values (P, c, V) are precomputed once per force evaluation, and
// the pair costs one division: 1/((r^2 + eta^2)(rhoA + rhoB)) gives both the
// viscosity's and the diffusion's denominators.
#pragma once

#include "primitives/Vec3.H"

namespace sphFoam
{
//- What the pair loop needs of one fluid particle.
struct FluidPoint
{
    rvec v;
    real rho, P, c, m;
    real V;   //!< m/rho
};

//- Per-particle accumulators of one force evaluation.
struct FluidRates
{
    rvec acc;
    real drho = 0;
    real muMax = 0;      //!< max_B h|v.r|/(r^2+eta^2): viscous time-step limit
    unsigned pairs = 0;  //!< neighbours within the support (for GPIPS)
};

template<class Kernel, class Viscosity, class Diffusion>
struct FluidPair
{
    Kernel kernel;
    Viscosity viscosity;
    Diffusion diffusion;

    //- r = x_A - x_B, r2 = |r|^2 with 0 < r2 < support2.
    SPH_HD void operator()(const FluidPoint& A, const FluidPoint& B, const rvec& r, real r2, FluidRates& out) const
    {
        const real F = kernel.gradFactor(r2);
        const rvec vAB = A.v - B.v;
        const real vr = dot(vAB, r);
        const real r2eta = r2 + viscosity.eta2;
        const real rhoSum = A.rho + B.rho;
        const real inv = real(1) / (r2eta * rhoSum);
        const real invR2eta = inv * rhoSum;
        const real mu = viscosity.muFromInverse(vr, invR2eta);
        const real Pi = viscosity.PiFromMu(mu, A.c + B.c, inv * r2eta);
        const real s = -B.m * (A.P + B.P + Pi) * F;
        out.acc += s * r;
        out.drho += B.m * vr * F;
        if constexpr (Diffusion::enabled) out.drho += diffusion.rate(A.rho, B.rho, B.V, r, F * r2 * invR2eta);
        const real muAbs = mu < 0 ? -mu : mu;
        out.muMax = muAbs > out.muMax ? muAbs : out.muMax;
        ++out.pairs;
    }
};
} // namespace sphFoam
