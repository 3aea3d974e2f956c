// Friction velocity v* of uniform flow (physics.md Eq. 10) and the Froude number.
#pragma once

namespace sphFoam
{
namespace openChannel
{
// Eq. 10: τ_b = ρ g R_h S0, so v* = sqrt(g R_h S0)
double vstar(double Rh, double S0);

//- Froude number Fr = V / sqrt(g H): supercritical when > 1 (physics.md §5).
double froude(double V, double H);
} // namespace openChannel
} // namespace sphFoam
