// What the pair loop reads of one fluid particle, and what it sums for one.
#pragma once

#include "primitives/Vec3.H"

namespace sphFoam
{
//- What the pair loop needs of one fluid particle. T: the lane type
//  (sph/math/lanes.H): a particle (real), or one per lane of a vector loop.
template<class T>
struct FluidPointOf
{
    Vec3<T> v;
    T rho, P, c, m;
    T V;   //!< m/rho
};
using FluidPoint = FluidPointOf<real>;

//- Per-particle accumulators of one force evaluation.
template<class T>
struct FluidRatesOf
{
    Vec3<T> acc;
    T drho = T(0);
    T muMax = T(0);      //!< max_B h|v.r|/(r^2+eta^2): viscous time-step limit
    unsigned pairs = 0;  //!< neighbours within the support (for GPIPS)
};
using FluidRates = FluidRatesOf<real>;

//- A viscosity model's part of one pair (FluidPair::terms): what it adds to
//  P_A + P_B along grad W (Pi: Monaghan's), the coefficient L of v_AB per unit
//  F (a_A += m_B L F v_AB: a physical viscosity), 1/(r^2 + eta^2) for the other
//  terms, and mu_AB = h v.r/(r^2 + eta^2) for the time-step limit.
template<class T>
struct ViscousPairOf
{
    T Pi, L, invR2eta, mu;
};
using ViscousPair = ViscousPairOf<real>;
} // namespace sphFoam
