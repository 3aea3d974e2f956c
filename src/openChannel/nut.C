#include "nut.H"

#include "openChannelConstants.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 21: ν_t(z) = (g S0 / a) (H − z) z
double nut(double z, double H, double S0, double a, double g) { return g * S0 / a * (H - z) * z; }

// Eq. 21 at z = H/2: ν_t,max = g S0 H² / (4 a)
double nutMax(double H, double S0, double a, double g) { return nut(0.5 * H, H, S0, a, g); }

// H² / ν_t,max
double diffusionTime(double H, double S0, double a, double g) { return H * H / nutMax(H, S0, a, g); }
} // namespace openChannel
} // namespace sphFoam
