// Friction velocity v* of uniform flow (doc/physics.md §4.1, Eq. 10) and the Froude number.
#pragma once

#include "openChannelConstants.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 10: τ_b = ρ g R_h S0, so v* = sqrt(g R_h S0)
double vstar(double Rh, double S0, double g = gravity);

//- Froude number Fr = V / sqrt(g H): supercritical when > 1 (doc/physics.md §4.1, §7.1).
double froude(double V, double H, double g = gravity);
} // namespace openChannel
} // namespace sphFoam
