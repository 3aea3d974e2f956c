// Density diffusion terms added to the continuity equation (1). Each is a small
// struct with `enabled` (a disabled term compiles out of the pair loop) and
//   rate(rhoA, rhoB, mB, r, r2, F, g)  -> contribution to d rho_A / dt
// where grad_A W_AB = F r_AB, and fromScene(scene) (host) that makes it from the
// case's coefficients. sph/options/SchemeOptions.H lists them.
//
//   none                : no diffusion (the paper's scheme).
//   molteniColagrossi   : Molteni & Colagrossi (2009) delta-SPH,
//       d rho_A/dt += 2 delta h cs sum_B (rho_A - rho_B) (r_AB . grad_A W_AB)/(r_AB^2 + eta^2) m_B/rho_B
//       which smooths density noise but, under gravity, also the hydrostatic
//       gradient (a known drift near the bed).
//   fourtakas           : Fourtakas et al. (2019): the same, on the dynamic part of
//       the density only, rho_AB - rho^H_AB, with the hydrostatic difference
//       linearised (compressibility < 1 %): rho^H_A - rho^H_B = rho0 (g . r_AB) / cs^2.
#pragma once

#include "primitives/Vec3.H"
#include "sph/math/lanes.H"

namespace sphFoam
{
struct NoDensityDiffusion
{
    static constexpr bool enabled = false;
    static constexpr const char* name = "none";
    template<class T = real>
    SPH_HD T rate(NoDeduce<T>, NoDeduce<T>, NoDeduce<T>, const Vec3<NoDeduce<T>>&, NoDeduce<T>) const { return T(0); }
    SPH_HD real rate(real, real, real, const rvec&, real, real) const { return 0; }
    template<class Scene> static NoDensityDiffusion fromScene(const Scene&) { return {}; }
};

struct DensityDiffusionMolteniColagrossi2009
{
    static constexpr bool enabled = true;
    static constexpr const char* name = "molteniColagrossi";
    real coeff, eta2;   //!< coeff = 2 delta h cs

    DensityDiffusionMolteniColagrossi2009(double delta, double h, double cs)
        : coeff(real(2 * delta * h * cs)), eta2(real(0.01 * h * h)) {}

    //- T: the lane type (sph/math/lanes.H), real unless a vector loop names it.
    template<class T = real>
    SPH_HD T rate(NoDeduce<T> rhoA, NoDeduce<T> rhoB, NoDeduce<T> VB, const Vec3<NoDeduce<T>>&, NoDeduce<T> G) const
    {
        return coeff * (rhoA - rhoB) * G * VB;
    }
    SPH_HD real rate(real rhoA, real rhoB, real mB, const rvec& r, real r2, real F) const
    {
        return rate(rhoA, rhoB, mB / rhoB, r, F * r2 / (r2 + eta2));
    }
    template<class Scene>
    static DensityDiffusionMolteniColagrossi2009 fromScene(const Scene& s)
    {
        return DensityDiffusionMolteniColagrossi2009(s.delta, s.h(), s.cs);
    }
};

struct DensityDiffusionFourtakas2019
{
    static constexpr bool enabled = true;
    static constexpr const char* name = "fourtakas";
    real coeff, eta2;
    rvec gScaled;   //!< rho0 g / cs^2

    DensityDiffusionFourtakas2019(double delta, double h, double cs, double rho0, const dvec& g)
        : coeff(real(2 * delta * h * cs)), eta2(real(0.01 * h * h)),
          gScaled(real(rho0 * g.x / (cs * cs)), real(rho0 * g.y / (cs * cs)), real(rho0 * g.z / (cs * cs)))
    {}

    //- T: the lane type (sph/math/lanes.H), real unless a vector loop names it.
    template<class T = real>
    SPH_HD T rate(NoDeduce<T> rhoA, NoDeduce<T> rhoB, NoDeduce<T> VB, const Vec3<NoDeduce<T>>& r, NoDeduce<T> G) const
    {
        const T dynamic = (rhoA - rhoB) - (gScaled.x * r.x + gScaled.y * r.y + gScaled.z * r.z);
        return coeff * dynamic * G * VB;
    }
    SPH_HD real rate(real rhoA, real rhoB, real mB, const rvec& r, real r2, real F) const
    {
        return rate(rhoA, rhoB, mB / rhoB, r, F * r2 / (r2 + eta2));
    }
    template<class Scene>
    static DensityDiffusionFourtakas2019 fromScene(const Scene& s)
    {
        return DensityDiffusionFourtakas2019(s.delta, s.h(), s.cs, s.rho0, s.g);
    }
};
} // namespace sphFoam
