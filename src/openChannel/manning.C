#include "manning.H"

#include "bracketedRoot.H"
#include "sectionGeometry.H"

#include <cmath>

namespace sphFoam
{
namespace openChannel
{
// Eq. 11: V = R_h^{2/3} S^{1/2} / n
double manningVelocity(double Rh, double S, double n) { return std::cbrt(Rh * Rh) * std::sqrt(S) / n; }

// Eq. 11: S_w = n² V² / R_h^{4/3}
double manningSlope(double Rh, double V, double n) { return n * n * V * V / std::pow(Rh, 4.0 / 3.0); }

// Eq. 11: n = R_h^{2/3} S^{1/2} / V
double manningN(double Rh, double S, double V) { return std::cbrt(Rh * Rh) * std::sqrt(S) / V; }

// Eq. 11 (wide): H = (q n / √S0)^{3/5}
double normalDepthWide(double q, double S0, double n) { return std::pow(q * n / std::sqrt(S0), 0.6); }

double normalDepth(const Section& s, double q, double S0, double n)
{
    const double Hwide = normalDepthWide(q, S0, n);
    if (s.wide()) return Hwide;
    // Eq. 11 with R_h = BH/(B+2H): q(H) = H R_h^{2/3} √S0 / n rises monotonically
    // with H, and exceeds the wide value's depth (R_h < H).
    if (s.sideSlope == 0)
        return increasingRoot([&](double H) { return H * manningVelocity(hydraulicRadius(s, H), S0, n) - q; },
                              Hwide, "the normal depth (Manning, rectangular section)");
    // Trapezoid: Q(H) = A V(R_h) rises monotonically with H (A and R_h both do);
    // q is Q per unit of the bottom width B.
    return increasingRoot([&](double H) { return sectionDischarge(s, H, S0, n) / s.width - q; }, Hwide,
                          "the normal depth (Manning, trapezoidal section)");
}

// Eq. 11 times the area: Q = A R_h^{2/3} S^{1/2} / n
double sectionDischarge(const Section& s, double H, double S, double n)
{
    return sectionArea(s, H) * manningVelocity(hydraulicRadius(s, H), S, n);
}
} // namespace openChannel
} // namespace sphFoam
