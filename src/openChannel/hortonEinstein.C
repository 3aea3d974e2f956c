#include "hortonEinstein.H"

#include <algorithm>
#include <cmath>

namespace sphFoam
{
namespace openChannel
{
namespace
{
double largestN(const std::vector<PerimeterPart>& parts)
{
    double n = 0;
    for (const PerimeterPart& p : parts) n = std::max(n, p.n);
    return n;
}

// Σ P_i (n_i/nRef)^{3/2}: each subarea's A_i = P_i R_i in units of (nRef V/√S0)^{3/2}.
// Scaled by the largest n so that equal n give ratios of exactly 1 and n_c = n
// to the last bit (a design with one roughness is the one-n design).
double weightedSum(const std::vector<PerimeterPart>& parts, double nRef)
{
    double s = 0;
    for (const PerimeterPart& p : parts) s += p.P * std::pow(p.n / nRef, 1.5);
    return s;
}
} // namespace

// Eq. H6: n_c = [ Σ P_i n_i^{3/2} / P ]^{2/3}
double hortonEinsteinN(const std::vector<PerimeterPart>& parts)
{
    double P = 0;
    for (const PerimeterPart& p : parts) P += p.P;
    const double nRef = largestN(parts);
    return nRef * std::pow(weightedSum(parts, nRef) / P, 2.0 / 3.0);
}

// Eq. H7: R_i = (n_i V / √S0)^{3/2}
double hortonEinsteinRadius(double n, double V, double S0) { return std::pow(n * V / std::sqrt(S0), 1.5); }

// Eq. H8: τ_k P_k / Σ τ_i P_i with τ_i ∝ R_i ∝ n_i^{3/2}
double hortonEinsteinShare(const std::vector<PerimeterPart>& parts, std::size_t k)
{
    const double nRef = largestN(parts);
    return parts[k].P * std::pow(parts[k].n / nRef, 1.5) / weightedSum(parts, nRef);
}
} // namespace openChannel
} // namespace sphFoam
