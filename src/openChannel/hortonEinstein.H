// Composite roughness of a section whose bed and walls differ, by the
// Horton–Einstein rule (Horton 1933, Einstein 1934, as in Chow 1959,
// Open-Channel Hydraulics §6-5; doc/physics.md §4.9, Eqs. H6-H8): the area is
// split into subareas, one per part i of the wetted perimeter P_i with its
// Manning n_i, each flowing at the section's mean velocity V.
#pragma once

#include <vector>

namespace sphFoam
{
namespace openChannel
{
struct PerimeterPart
{
    double P = 0;   //!< wetted perimeter of the part (m)
    double n = 0;   //!< its Manning n (s/m^{1/3})
};

// Eq. H6: n_c = [ Σ P_i n_i^{3/2} / Σ P_i ]^{2/3}
double hortonEinsteinN(const std::vector<PerimeterPart>& parts);

// Eq. H7: the subarea's hydraulic radius at the common velocity V, from Manning:
// R_i = (n_i V / √S0)^{3/2}   (Σ P_i R_i = A)
double hortonEinsteinRadius(double n, double V, double S0);

// Eq. H8: share of the boundary shear force τ_i P_i (τ_i = ρ g R_i S0) carried
// by part k: P_k n_k^{3/2} / Σ P_i n_i^{3/2}
double hortonEinsteinShare(const std::vector<PerimeterPart>& parts, std::size_t k);
} // namespace openChannel
} // namespace sphFoam
