// The hydraulics of a 3-D channel with side walls from its particles
// (doc/physics.md §4.9, Eq. H5; bed at z = 0, flow along +x), over a reach of
// length L of a section of bottom width B and side slope m:
//   A = sum V_i / L,  Q = sum V_i u_i / L          (V_i = m_i / rho_i)
//   H from A = (B + m H) H,  P = B + 2 H sqrt(1 + m^2),  Rh = A / P,  T = B + 2 m H
//   V = Q / A,  q = Q / B (per unit of the bottom width, as channelDesign's q)
//   v* = sqrt(g Rh S0) (Eq. 10),  n from V, Rh, S0 (Eq. 11),  ks from n (Eq. 15),
//   Fr = V / sqrt(g A/T)
#pragma once

#include "OpenChannelAnalysis.H"

namespace sphFoam
{
//- The depth H at which the section's area is A.
double sectionDepth(double A, double B, double m);
//- H, q, V, Rh, vstar, n, ks, Fr of r and the section's B, m, A, P, Q (r.cross).
void sectionHydraulics(OpenChannelResult& r, const ParticleSet& fluid, const OpenChannelInputs& in);
} // namespace sphFoam
