// Effective distance d_e of the friction stress (doc/physics.md §4.7, Eqs. 23, 24).
#pragma once

#include "openChannelConstants.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 24: d_e = Ce dx
double effectiveDistance(double Ce, double dx);

// Eq. 23 [R] solved for d_e:  C_rough (a ln(d_e/ks) + b)² = g S0 (H − d_e).
// On d_e in (ks e^{−b/a}, H) the left side rises from 0 and the right side falls
// to 0, so that branch has exactly one root (the physical one, where the profile
// velocity of Eq. 19 at d_e is positive). Throws FatalError when the branch is empty.
double effectiveDistanceFromCrough(double Crough, double a, double b, double ks, double S0, double H,
                                   double g = gravity);
} // namespace openChannel
} // namespace sphFoam
