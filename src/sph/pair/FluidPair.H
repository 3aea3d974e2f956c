// The physics of one fluid-fluid pair, HOOMD-evaluator style: a small struct of
// constants; terms() computes what the two particles share, addTo() applies it
// to one side. The gather loop (operator(): A's rates only) and the symmetric
// loop (both(): the pair once, A and B) call the same code.
// Composes the kernel, the viscosity model and the density diffusion chosen
// by the case (template parameters: a term that is off compiles out).
//
// Equations (doc/physics.md §2.1):
//   (1) d rho_A/dt = sum_B m_B v_AB . grad_A W_AB   (+ density diffusion)
//   (2) dv_A/dt    = -sum_B m_B (P_A + P_B + Pi_AB) grad_A W_AB,  P = p/rho^2
//                    (+ sum_B m_B L_AB F v_AB for a physical viscosity, Eq. L1)
// Per-particle values (P, c, V) are precomputed once per force evaluation, and
// the pair costs one division, the viscosity model's (Viscosity::pair): for the
// artificial one 1/((r^2 + eta^2)(rhoA + rhoB)) gives both the viscosity's and
// the diffusion's denominators.
#pragma once

#include "primitives/Vec3.H"
#include "sph/math/fastMath.H"
#include "sph/pair/FluidPoint.H"

namespace sphFoam
{
//- What a pair A, B shares (r = x_A - x_B); each side's rates follow from it
//  with the other particle's mass and volume (FluidPair::addTo). T: the lane
//  type (sph/math/lanes.H): one pair (real) or one pair per lane.
template<class T>
struct PairTermsOf
{
    T F;          //!< grad_A W_AB = F r_AB (grad_B W_BA = -F r_AB)
    T vr;         //!< v_AB . r_AB = v_BA . r_BA
    T C;          //!< (P_A + P_B + Pi_AB) F
    T D;          //!< density diffusion: D V_B for A, -D V_A for B
    T muAbs;      //!< |mu_AB|
    T L;          //!< a physical viscosity's L_AB F (Viscosity::alongVelocity only)
    Vec3<T> vAB;  //!< v_A - v_B (Viscosity::alongVelocity only)
};
using PairTerms = PairTermsOf<real>;

template<class Kernel, class Viscosity, class Diffusion>
struct FluidPair
{
    Kernel kernel;
    Viscosity viscosity;
    Diffusion diffusion;

    //- The shared pieces of the pair; r = x_A - x_B, r2 = |r|^2 < support2.
    template<class T>
    SPH_HD PairTermsOf<T> terms(const FluidPointOf<T>& A, const FluidPointOf<T>& B, const Vec3<T>& r,
                                NoDeduce<T> r2) const
    {
        PairTermsOf<T> t;
        t.F = kernel.template gradFactor<T>(r2);
        const Vec3<T> vAB = A.v - B.v;
        t.vr = dot(vAB, r);
        const ViscousPairOf<T> vp = viscosity.pair(A, B, t.vr, r2);
        t.C = (A.P + B.P + vp.Pi) * t.F;
        if constexpr (Viscosity::alongVelocity)
        {
            t.L = vp.L * t.F;
            t.vAB = vAB;
        }
        // Every diffusion term is D_AB V_B, linear in V_B, with D_BA = -D_AB
        // (rho_B - rho_A and, Fourtakas, g . r_BA change sign with the swap):
        // the rate at unit volume is the part both sides share.
        if constexpr (Diffusion::enabled)
            t.D = diffusion.template rate<T>(A.rho, B.rho, T(1), r, t.F * r2 * vp.invR2eta);
        else
            t.D = T(0);
        t.muAbs = Lanes<T>::abs(vp.mu);
        return t;
    }

    //- Add the pair's contribution to one side: side = +1 for A (other = B,
    //  pair vector r = r_AB), -1 for B (other = A, pair vector r_BA = -r):
    //    acc  += -m_other C r_side = -side m_other C r
    //    drho += m_other vr F + side D V_other
    //    acc  += side m_other L v_AB        (a physical viscosity: v_BA = -v_AB)
    //  (The caller counts the pair: a vector loop counts its lanes.)
    template<class T>
    SPH_HD static void addTo(const PairTermsOf<T>& t, real side, const FluidPointOf<T>& other, const Vec3<T>& r,
                             FluidRatesOf<T>& out)
    {
        out.acc += (-side * other.m * t.C) * r;
        if constexpr (Viscosity::alongVelocity) out.acc += (side * other.m * t.L) * t.vAB;
        out.drho += other.m * t.vr * t.F;
        if constexpr (Diffusion::enabled) out.drho += side * t.D * other.V;
        out.muMax = Lanes<T>::max(t.muAbs, out.muMax);
    }

    //- Gather: add the pair's contribution to A's rates. r = x_A - x_B,
    //  r2 = |r|^2 < support2 (the back ends skip A itself).
    SPH_HD void operator()(const FluidPoint& A, const FluidPoint& B, const rvec& r, real r2, FluidRates& out) const
    {
        addTo(terms(A, B, r, r2), real(1), B, r, out);
        ++out.pairs;
    }

    //- Symmetric (Newton's third law): the pair once, into both A's and B's rates.
    SPH_HD void both(const FluidPoint& A, const FluidPoint& B, const rvec& r, real r2, FluidRates& outA,
                     FluidRates& outB) const
    {
        const PairTerms t = terms(A, B, r, r2);
        addTo(t, real(1), B, r, outA);
        addTo(t, real(-1), A, r, outB);
        ++outA.pairs;
        ++outB.pairs;
    }
};
} // namespace sphFoam
