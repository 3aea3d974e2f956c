// The physics of one fluid-fluid pair, HOOMD-evaluator style: a small struct of
// constants, one method that adds the pair's contribution to A's accumulators.
// Composes the kernel, the viscosity model and the density diffusion chosen
// by the case (template parameters: a term that is off compiles out).
//
// Equations (physics.md):
//   (1) d rho_A/dt = sum_B m_B v_AB . grad_A W_AB   (+ density diffusion)
//   (2) dv_A/dt    = -sum_B m_B (P_A + P_B + Pi_AB) grad_A W_AB,  P = p/rho^2
// Per-particle values (P, c) are precomputed once per force evaluation.
#pragma once

#include "primitives/Vec3.H"

namespace sphFoam
{
//- What the pair loop needs of one fluid particle.
struct FluidPoint
{
    rvec v;
    real rho, P, c, m;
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
        const real Pi = viscosity.Pi(vr, r2, A.c, B.c, A.rho, B.rho);
        const real s = -B.m * (A.P + B.P + Pi) * F;
        out.acc += s * r;
        out.drho += B.m * vr * F;
        if constexpr (Diffusion::enabled) out.drho += diffusion.rate(A.rho, B.rho, B.m, r, r2, F);
        const real mu = viscosity.mu(vr < 0 ? -vr : vr, r2);
        out.muMax = mu > out.muMax ? mu : out.muMax;
        ++out.pairs;
    }
};
} // namespace sphFoam
