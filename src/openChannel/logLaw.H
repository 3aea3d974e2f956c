// Rough-bed logarithmic law of the wall and its depth average (doc/physics.md §4.3, Eqs. 12-14).
#pragma once

#include "openChannelConstants.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 12: v(z)/v* = (1/κ) ln(z/ks) + 8.5
double logLawVelocity(double z, double vstar, double ks);

// Eq. 13: V = (v*/κ) ln(11 R_h / ks)
double logLawMeanVelocity(double vstar, double Rh, double ks);

// Eq. 14: τ(z)/ρ = g (H − z) S0
double shearStress(double z, double H, double S0, double g = gravity);
} // namespace openChannel
} // namespace sphFoam
