#include "hydraulicRadius.H"

#include "sectionGeometry.H"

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
    if (s.wide()) return hydraulicRadiusWide(H);
    if (s.sideSlope == 0) return hydraulicRadiusRectangular(s.width, H);
    return sectionArea(s, H) / wettedPerimeter(s, H);
}
} // namespace openChannel
} // namespace sphFoam
