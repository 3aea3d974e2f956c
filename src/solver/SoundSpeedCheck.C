#include "SoundSpeedCheck.H"

#include "ParticleSet.H"
#include "case/SceneParameters.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sphFoam
{
double flowSpeedScale(const SceneParameters& scene, const ParticleSet& fluid)
{
    const dvec& g = scene.g;
    const double gMag = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
    double fastest2 = 0, lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < fluid.size(); ++i)
    {
        const rvec& u = fluid.U[i];
        fastest2 = std::max(fastest2, double(u.x) * u.x + double(u.y) * u.y + double(u.z) * u.z);
        if (gMag > 0)
        {
            const dvec& x = fluid.x[i];
            const double along = -(x.x * g.x + x.y * g.y + x.z * g.z) / gMag;   // height against g
            lo = std::min(lo, along);
            hi = std::max(hi, along);
        }
    }
    const double fall = gMag > 0 && hi > lo ? std::sqrt(2 * gMag * (hi - lo)) : 0;
    return std::max(std::sqrt(fastest2), fall);
}

std::string soundSpeedWarning(const SceneParameters& scene, const ParticleSet& fluid)
{
    const double U = flowSpeedScale(scene, fluid);
    if (!(U > 0) || scene.cs >= 5 * U) return {};
    std::ostringstream os;
    os.precision(3);
    os << "    warning: cs " << scene.cs << " m/s is " << scene.cs / U << " times the flow's speed scale " << U
       << " m/s (the fastest particle at the start, or sqrt(2 g H) of the water's height): weakly compressible SPH"
          " wants cs >= 10 times it (density errors ~ (U/cs)^2); constant/transportProperties cs\n";
    return os.str();
}
} // namespace sphFoam
