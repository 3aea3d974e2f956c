// Laminar (physical) viscosity of Morris, Fox & Zhu (1997), doc/physics.md §2.2,
// Eq. (L1), with a constant kinematic viscosity nu (mu = rho nu):
//   a_A += sum_B m_B (mu_A + mu_B) (r_AB . grad_A W_AB) / (rho_A rho_B (r_AB^2 + eta^2)) v_AB
//        = sum_B m_B nu (rho_A + rho_B) F r_AB^2 / (rho_A rho_B (r_AB^2 + eta^2)) v_AB,
// eta^2 = 0.01 h^2; it replaces the artificial viscosity (no Pi_AB). The term
// is symmetric in A, B with v_BA = -v_AB: momentum is conserved pair by pair.
// Time step: Morris's viscous bound dt <= 0.125 h^2 / nu beside the CFL limits.
// sphSchemes: viscosity { type laminar; nu 1e-6; }   (m^2/s; water at 20 C: 1.0e-6)
// Contract: see MonaghanArtificial.H.
#pragma once

#include "primitives/precision.H"
#include "sph/math/fastMath.H"
#include "sph/pair/FluidPoint.H"

#include <ostream>

namespace sphFoam
{
struct LaminarViscosityMorris1997
{
    static constexpr const char* name = "laminar";
    static constexpr bool alongVelocity = true;
    real nu, h, eta2;

    LaminarViscosityMorris1997(double nu_, double h_) : nu(real(nu_)), h(real(h_)), eta2(real(0.01 * h_ * h_)) {}

    //- The pair's part, one division as the artificial viscosity's:
    //  1/((r^2 + eta^2) rhoA rhoB) gives 1/(r^2 + eta^2) and the term's own
    //  denominator. L = nu (rhoA + rhoB) r^2 / (rhoA rhoB (r^2 + eta^2)), times F
    //  in FluidPair. mu (h v.r/(r^2 + eta^2)) feeds the Courant limit as before.
    //- T: the lane type (sph/math/lanes.H), deduced from the particles.
    template<class T>
    SPH_HD ViscousPairOf<T> pair(const FluidPointOf<T>& A, const FluidPointOf<T>& B, NoDeduce<T> vr,
                                 NoDeduce<T> r2) const
    {
        const T r2eta = r2 + eta2;
        const T rhoProd = A.rho * B.rho;
        const T inv = reciprocal<T>(r2eta * rhoProd);
        ViscousPairOf<T> p;
        p.invR2eta = inv * rhoProd;
        p.mu = h * vr * p.invR2eta;
        p.Pi = T(0);
        p.L = nu * (A.rho + B.rho) * r2 * inv;
        return p;
    }

    template<class Dict, class Scene>
    static void read(const Dict& d, Scene& s)
    {
        s.nu = d.template getCheck<double>("nu", [](double v) { return v > 0; },
                                           "a positive kinematic viscosity (m^2/s; water 1e-6)");
    }
    template<class Scene>
    static LaminarViscosityMorris1997 fromScene(const Scene& s) { return LaminarViscosityMorris1997(s.nu, s.h()); }
    template<class Scene>
    static void describe(std::ostream& os, const Scene& s) { os << "nu " << s.nu; }
    //- Morris et al. (1997): dt <= 0.125 h^2 / nu.
    template<class Scene>
    static double maxTimeStep(const Scene& s) { return 0.125 * s.h() * s.h() / s.nu; }
};
} // namespace sphFoam
