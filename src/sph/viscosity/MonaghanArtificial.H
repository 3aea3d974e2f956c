// Monaghan artificial viscosity, doc/physics.md §2.2, Eqs. (3)-(4):
//   Pi_AB = (-alpha cbar mu + beta mu^2) / rhobar   when v_AB . r_AB < 0, else 0
//   mu_AB = h v_AB . r_AB / (r_AB^2 + eta^2),  eta^2 = 0.01 h^2
// alpha is the case input the similarity criterion (Eq. 30) chooses with dx.
// sphSchemes: viscosity { type artificial; alpha 0.01; beta 0; }
// Viscosity contract (every viscosity struct; sph/options/SchemeOptions.H lists them):
//   name, alongVelocity (adds a term along v_AB: FluidPair keeps v_AB then)
//   pair(A, B, vr, r2)   the ViscousPair of the pair (sph/pair/FluidPoint.H), one division
//   read(dict, scene)    its coefficients from the viscosity sub-dictionary (host)
//   fromScene(scene)     the struct from the scene's coefficients (host)
//   describe(os, scene)  its coefficients for the log
//   maxTimeStep(scene)   a time-step bound of its own (s), beside the CFL limits
#pragma once

#include "primitives/precision.H"
#include "sph/math/fastMath.H"
#include "sph/pair/FluidPoint.H"

#include <ostream>

namespace sphFoam
{
struct MonaghanArtificialViscosity
{
    static constexpr const char* name = "artificial";
    static constexpr bool alongVelocity = false;
    real alpha, beta, h, eta2;

    MonaghanArtificialViscosity(double alpha_, double beta_, double h_)
        : alpha(real(alpha_)), beta(real(beta_)), h(real(h_)), eta2(real(0.01 * h_ * h_))
    {}

    //- mu_AB from v.r and 1/(r^2 + eta^2) (also the time-step limit's term).
    SPH_HD real mu(real vr, real r2) const { return h * vr / (r2 + eta2); }
    template<class T = real>
    SPH_HD T muFromInverse(NoDeduce<T> vr, NoDeduce<T> invR2eta) const { return h * vr * invR2eta; }

    template<class T = real>
    SPH_HD T PiFromMu(NoDeduce<T> muAB, NoDeduce<T> cSum, NoDeduce<T> invRhoSum) const
    {
        return Lanes<T>::select(muAB < 0, (-alpha * cSum * muAB + real(2) * beta * muAB * muAB) * invRhoSum, T(0));
    }

    SPH_HD real Pi(real vr, real r2, real cA, real cB, real rhoA, real rhoB) const
    {
        return PiFromMu(mu(vr, r2), cA + cB, real(1) / (rhoA + rhoB));
    }

    //- T: the lane type (sph/math/lanes.H), deduced from the particles.
    template<class T>
    SPH_HD ViscousPairOf<T> pair(const FluidPointOf<T>& A, const FluidPointOf<T>& B, NoDeduce<T> vr,
                                 NoDeduce<T> r2) const
    {
        const T r2eta = r2 + eta2;
        const T rhoSum = A.rho + B.rho;
        const T inv = reciprocal<T>(r2eta * rhoSum);
        ViscousPairOf<T> p;
        p.invR2eta = inv * rhoSum;
        p.mu = muFromInverse<T>(vr, p.invR2eta);
        p.Pi = PiFromMu<T>(p.mu, A.c + B.c, inv * r2eta);
        p.L = T(0);
        return p;
    }

    template<class Dict, class Scene>
    static void read(const Dict& d, Scene& s)
    {
        s.alpha = d.template getCheck<double>("alpha", [](double v) { return v >= 0; }, "a non-negative coefficient");
        s.beta = d.found("beta") ? d.template getCheck<double>("beta", [](double v) { return v >= 0; }, "a non-negative coefficient") : 0.0;
    }
    template<class Scene>
    static MonaghanArtificialViscosity fromScene(const Scene& s) { return MonaghanArtificialViscosity(s.alpha, s.beta, s.h()); }
    template<class Scene>
    static void describe(std::ostream& os, const Scene& s) { os << "alpha " << s.alpha << " beta " << s.beta; }
    template<class Scene>
    static double maxTimeStep(const Scene&) { return 1e300; }
};
} // namespace sphFoam
