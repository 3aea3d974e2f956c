#include "hydraulicRadius.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 10 (wide): R_h = H
double hydraulicRadiusWide(double H) { return H; }

// Eq. 10 (rectangular): R_h = B H / (B + 2 H)
double hydraulicRadiusRectangular(double B, double H) { return B * H / (B + 2 * H); }

double hydraulicRadius(const Section& s, double H)
{
    return s.wide() ? hydraulicRadiusWide(H) : hydraulicRadiusRectangular(s.width, H);
}
} // namespace openChannel
} // namespace sphFoam
