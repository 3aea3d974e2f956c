#include "hortonEinstein.H"

#include <cmath>

namespace sphFoam
{
namespace openChannel
{
namespace
{
// Σ P_i n_i^{3/2}: each subarea's A_i = P_i R_i in units of (V/√S0)^{3/2}.
double weightedSum(const std::vector<PerimeterPart>& parts)
{
    double s = 0;
    for (const PerimeterPart& p : parts) s += p.P * std::pow(p.n, 1.5);
    return s;
}
} // namespace

// Eq. H6: n_c = [ Σ P_i n_i^{3/2} / P ]^{2/3}
double hortonEinsteinN(const std::vector<PerimeterPart>& parts)
{
    double P = 0;
    for (const PerimeterPart& p : parts) P += p.P;
    return std::pow(weightedSum(parts) / P, 2.0 / 3.0);
}

// Eq. H7: R_i = (n_i V / √S0)^{3/2}
double hortonEinsteinRadius(double n, double V, double S0) { return std::pow(n * V / std::sqrt(S0), 1.5); }

// Eq. H8: τ_k P_k / Σ τ_i P_i with τ_i ∝ R_i ∝ n_i^{3/2}
double hortonEinsteinShare(const std::vector<PerimeterPart>& parts, std::size_t k)
{
    return parts[k].P * std::pow(parts[k].n, 1.5) / weightedSum(parts);
}
} // namespace openChannel
} // namespace sphFoam
