#include "runCost.H"

#include "nut.H"

#include <algorithm>
#include <cmath>

namespace sphFoam
{
namespace openChannel
{
RunEstimate estimateRun(const RunSettings& s, double H, double dx, double width, double V, double S0, double a)
{
    RunEstimate r;
    const double length = s.length > 0 ? s.length : s.lengthOverH * H;
    // A periodic axis must be a whole number of dx.
    r.nx = std::max(1L, std::lround(length / dx));
    r.length = r.nx * dx;
    r.nz = std::max(1L, std::lround(H / dx));
    r.ny = width > 0 ? std::max(1L, std::lround(width / dx)) : 1;
    r.nParticles = double(r.nx) * double(r.ny) * double(r.nz);
    r.h = s.hdx * dx;
    r.cs = s.csFactor * V;
    r.dt = s.CFL * r.h / r.cs;
    // Eq. 21 at mid-depth: ν_t,max = g S0 H² / (4 a)
    r.nutMax = nutMax(H, S0, a);
    r.diffusionTime = diffusionTime(H, S0, a);
    r.settlingTime = s.settlingDiffusionTimes * r.diffusionTime;
    r.nSteps = std::ceil(r.settlingTime / r.dt);
    r.particleEvaluations = r.nParticles * r.nSteps * s.evaluationsPerStep;
    return r;
}
} // namespace openChannel
} // namespace sphFoam
