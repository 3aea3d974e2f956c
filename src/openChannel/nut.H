// Turbulent kinematic viscosity implied by the fitted SPH profile (doc/physics.md §4.6, Eqs. 20, 21).
#pragma once

#include "openChannelConstants.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 21 (from Eqs. 14, 19, 20): ν_t(z) = (g S0 / a) (H − z) z   (parabolic)
double nut(double z, double H, double S0, double a, double g = gravity);

// Eq. 21 at mid-depth z = H/2, its maximum: ν_t,max = g S0 H² / (4 a)
double nutMax(double H, double S0, double a, double g = gravity);

//- Diffusion time of the depth, H² / ν_t,max = 4 a / (g S0): the time scale on
//  which the velocity profile of a run settles.
double diffusionTime(double H, double S0, double a, double g = gravity);
} // namespace openChannel
} // namespace sphFoam
