#include "vstar.H"

#include "openChannelConstants.H"

#include <cmath>

namespace sphFoam
{
namespace openChannel
{
// Eq. 10: v* = sqrt(g R_h S0)
double vstar(double Rh, double S0, double g) { return std::sqrt(g * Rh * S0); }

// Fr = V / sqrt(g H)
double froude(double V, double H, double g) { return V / std::sqrt(g * H); }
} // namespace openChannel
} // namespace sphFoam
