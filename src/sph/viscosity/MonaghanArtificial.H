// Monaghan artificial viscosity, physics.md Eqs. (3)-(4):
//   Pi_AB = (-alpha cbar mu + beta mu^2) / rhobar   when v_AB . r_AB < 0, else 0
//   mu_AB = h v_AB . r_AB / (r_AB^2 + eta^2),  eta^2 = 0.01 h^2
// alpha is the case input the similarity criterion (Eq. 30) chooses with dx.
#pragma once

#include "primitives/precision.H"

namespace sphFoam
{
struct MonaghanArtificialViscosity
{
    static constexpr const char* name = "artificial";
    real alpha, beta, h, eta2;

    MonaghanArtificialViscosity(double alpha_, double beta_, double h_)
        : alpha(real(alpha_)), beta(real(beta_)), h(real(h_)), eta2(real(0.01 * h_ * h_))
    {}

    //- mu_AB (also used by the time-step limit).
    SPH_HD real mu(real vr, real r2) const { return h * vr / (r2 + eta2); }

    SPH_HD real Pi(real vr, real r2, real cA, real cB, real rhoA, real rhoB) const
    {
        if (vr >= 0) return 0;
        const real m = mu(vr, r2);
        return (-alpha * real(0.5) * (cA + cB) * m + beta * m * m) / (real(0.5) * (rhoA + rhoB));
    }
};
} // namespace sphFoam
