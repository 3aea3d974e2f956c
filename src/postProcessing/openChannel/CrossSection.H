// The cross-section of a 3-D channel from one time's particles (or a time
// average's, each snapshot's masses divided by K), averaged along the reach:
//   cells     u(y, z): the volume-weighted mean u_x in cells of dx x dx over y-z
//             (z: the layers of the profile, edges from zEdge; y: columns
//             centred on the particle columns, their phase the circular mean of
//             y/dx over the particles), and fill = sum V / (L dx^2), the cell's
//             share of water (1 inside, less at the surface and the walls)
//   width     per column: depth h(y) = sum V / (L dx), q(y) = sum V u / (L dx)
//             (m^2/s), U = q/h
//   yCentre   the volume-weighted mean y (the axis of a symmetric section)
// and the centreline band the profile u(z) of a walled section is measured in:
// the particles within 0.75 dx of yCentre (one column when one lies on the
// axis, the two beside it when the axis falls between columns).
#pragma once

#include "ParticleSet.H"

#include <vector>

namespace sphFoam
{
struct CrossCell
{
    double y, z, u, fill;
};

struct WidthPoint
{
    double y, h, q, U;
};

struct CrossSectionResult
{
    bool sideWalls = false;        //!< a walled section (else periodic across y)
    double B = 0, sideSlope = 0;   //!< the section's bottom width and side slope (Eq. H5)
    double A = 0, P = 0, Q = 0;    //!< flow area, wetted perimeter at H, discharge (m^3/s)
    double yCentre = 0;
    double bedShare = 0;           //!< measured: the bed's share of the walls' friction force
    double bedShareDesign = -1;    //!< system/channelDesign's (Eq. H8); -1: no design
    double frictionBalance = 0;    //!< the friction's drag / the weight along the flow
    //- sqrt(tau / rho0) of the bed's shear within dx of the axis (measured)
    //  and the centreline fit's a over it (1/kappa = 2.5 for a log law of the
    //  local shear)
    double vstarCentre = 0, aOverVstarCentre = 0;
    bool wallShear = false;        //!< bedShare and frictionBalance were measured
    std::vector<CrossCell> cells;  //!< every cell of the rectangle the fluid spans, y slowest
    std::vector<WidthPoint> width;
};

//- The volume-weighted mean y of the fluid.
double volumeMeanY(const ParticleSet& fluid);
//- The particles within halfWidth of y = yCentre.
ParticleSet centrelineBand(const ParticleSet& fluid, double yCentre, double halfWidth);
//- u(y, z) and the width profile over a reach of `length`.
CrossSectionResult measureCrossSection(const ParticleSet& fluid, double length, double dx, double zEdge);
} // namespace sphFoam
