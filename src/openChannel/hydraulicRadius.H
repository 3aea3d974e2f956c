// Channel cross-section and its hydraulic radius R_h (doc/physics.md §4.1, Eq. 10).
#pragma once

namespace sphFoam
{
namespace openChannel
{
//- A wide channel (2-D x-z runs, unit width: R_h = H), a rectangular one of
//  width B or a trapezoidal one of bottom width B and side slope m (horizontal
//  : vertical; 3-D runs). width <= 0 means wide; sideSlope 0 is a rectangle.
//  Area, perimeter and top width: sectionGeometry.H.
struct Section
{
    double width = 0;       //!< B (m), the bottom width; 0: wide
    double sideSlope = 0;   //!< m, horizontal per vertical of each side wall; 0: vertical walls
    bool wide() const { return !(width > 0); }
    static Section wideChannel() { return Section{}; }
    static Section rectangular(double B) { return Section{B}; }
    static Section trapezoidal(double B, double m) { return Section{B, m}; }
};

// Eq. 10 (2-D, unit width): R_h ≈ H
double hydraulicRadiusWide(double H);

// Eq. 10 (3-D, rectangular of width B): R_h = B H / (B + 2 H)
double hydraulicRadiusRectangular(double B, double H);

//- R_h of the section at depth H: H (wide), BH/(B+2H) (rectangular), A/P
//  (trapezoidal, Eq. H5 in sectionGeometry.H).
double hydraulicRadius(const Section& s, double H);
} // namespace openChannel
} // namespace sphFoam
