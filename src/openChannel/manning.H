// Manning's formula and the normal depth of uniform flow (doc/physics.md §4.2, Eq. 11).
#pragma once

#include "hydraulicRadius.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 11: V = R_h^{2/3} S^{1/2} / n
double manningVelocity(double Rh, double S, double n);

// Eq. 11 inverted for the friction slope: S_w = n² V² / R_h^{4/3}
double manningSlope(double Rh, double V, double n);

// Eq. 11 inverted for n: n = R_h^{2/3} S^{1/2} / V (e.g. n measured from a run)
double manningN(double Rh, double S, double V);

// Eq. 11, wide channel, closed form: H = (q n / √S0)^{3/5}
double normalDepthWide(double q, double S0, double n);

//- Normal depth of the section for discharge per unit width q (m²/s; of the
//  bottom width B for a 3-D section, Q = q B): the H with q B = A(H) V(R_h(H))
//  (Eq. 11). Wide: the closed form; rectangular and trapezoidal: 1-D solve.
double normalDepth(const Section& s, double q, double S0, double n);

//- Eq. 11 over the section: Q = A R_h^{2/3} S^{1/2} / n (m³/s; wide: per unit width)
double sectionDischarge(const Section& s, double H, double S, double n);
} // namespace openChannel
} // namespace sphFoam
