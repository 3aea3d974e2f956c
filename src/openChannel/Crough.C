#include "Crough.H"

#include "openChannelConstants.H"
#include "velocityProfile.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 25: C_rough = g S0 (H − d_e) / (a ln(d_e/ks) + b)²
double Crough(double S0, double H, double de, double a, double b, double ks, double g)
{
    const double v = profileVelocity(de, a, b, ks);
    return g * S0 * (H - de) / (v * v);
}

// Eq. 8: C_rough = v*² / v_part²
double CroughFromVelocities(double vstar, double vPart) { return vstar * vstar / (vPart * vPart); }
} // namespace openChannel
} // namespace sphFoam
