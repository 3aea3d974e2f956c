// Roughness coefficient C_rough of the Boundary Friction Force (doc/physics.md §3.2, Eqs. 8, 9; §4.7, Eq. 25).
#pragma once

#include "openChannelConstants.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 25 [R]: C_rough = g S0 (H − d_e) / (a ln(d_e/ks) + b)²,  d_e = Ce dx (Eq. 24)
double Crough(double S0, double H, double de, double a, double b, double ks, double g = gravity);

// Eq. 8: v*² = C_rough v_part², so C_rough = (v* / v_part)²
double CroughFromVelocities(double vstar, double vPart);
} // namespace openChannel
} // namespace sphFoam
