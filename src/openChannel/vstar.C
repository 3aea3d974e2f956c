#include "vstar.H"

#include "openChannelConstants.H"

#include <cmath>

namespace sphFoam
{
namespace openChannel
{
// Eq. 10: v* = sqrt(g R_h S0)
double vstar(double Rh, double S0) { return std::sqrt(gravity * Rh * S0); }

// Fr = V / sqrt(g H)
double froude(double V, double H) { return V / std::sqrt(gravity * H); }
} // namespace openChannel
} // namespace sphFoam
