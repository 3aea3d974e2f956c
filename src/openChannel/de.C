#include "de.H"

#include "bracketedRoot.H"
#include "openChannelConstants.H"
#include "velocityProfile.H"

#include "error/error.H"

#include <cmath>
#include <limits>

namespace sphFoam
{
namespace openChannel
{
// Eq. 24: d_e = Ce dx
double effectiveDistance(double Ce, double dx) { return Ce * dx; }

// Eq. 23: C_rough (a ln(d_e/ks) + b)² − g S0 (H − d_e) = 0
double effectiveDistanceFromCrough(double Crough, double a, double b, double ks, double S0, double H, double g)
{
    const auto f = [&](double d) {
        const double v = profileVelocity(d, a, b, ks);
        return Crough * v * v - g * S0 * (H - d);
    };
    // Lower end of the physical branch: where Eq. 19's velocity is zero.
    double lo = ks * std::exp(-b / a);
    if (!(lo > 0)) lo = std::numeric_limits<double>::min();
    lo *= 1 + 1e-12;
    if (!(lo < H))
        throw FatalError("Eq. 23 has no effective distance below the depth: the profile "
                         "a ln(z/ks) + b is not positive anywhere in 0 < z < H");
    return bracketedRoot(f, lo, H, "the effective distance d_e (Eq. 23)");
}
} // namespace openChannel
} // namespace sphFoam
