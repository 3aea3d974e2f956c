#include "velocityProfile.H"

#include <cmath>

namespace sphFoam
{
namespace openChannel
{
// Eq. 19: v(z) = a ln(z/ks) + b
double profileVelocity(double z, double a, double b, double ks) { return a * std::log(z / ks) + b; }

// Eq. 22: b = V − a (ln(H/ks) − 1)
double profileIntercept(double V, double a, double H, double ks) { return V - a * (std::log(H / ks) - 1); }
} // namespace openChannel
} // namespace sphFoam
