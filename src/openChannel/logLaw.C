#include "logLaw.H"

#include "openChannelConstants.H"

#include <cmath>

namespace sphFoam
{
namespace openChannel
{
// Eq. 12: v(z) = v* ( (1/κ) ln(z/ks) + 8.5 )
double logLawVelocity(double z, double vstar, double ks) { return vstar * (std::log(z / ks) / kappa + 8.5); }

// Eq. 13: V = (v*/κ) ln(11 R_h / ks)
double logLawMeanVelocity(double vstar, double Rh, double ks) { return vstar / kappa * std::log(11 * Rh / ks); }

// Eq. 14: τ(z)/ρ = g (H − z) S0
double shearStress(double z, double H, double S0, double g) { return g * (H - z) * S0; }
} // namespace openChannel
} // namespace sphFoam
