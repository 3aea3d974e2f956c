#include "HydrostaticPressure.H"

#include "error/error.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace sphFoam
{
namespace validation
{
HydrostaticResult analyseHydrostatic(const std::vector<ParticleSet>& snapshots, const ParticleSet& boundary,
                                     const HydrostaticInputs& in)
{
    if (snapshots.empty()) throw FatalError("hydrostaticPressure: no snapshot to analyse");
    if (boundary.size() == 0) throw FatalError("hydrostaticPressure: the case has no wall particles");
    dvec lo = boundary.x[0], hi = boundary.x[0];
    for (const auto& x : boundary.x)
        for (int a = 0; a < 3; ++a) { lo[a] = std::min(lo[a], x[a]); hi[a] = std::max(hi[a], x[a]); }
    const bool threeD = in.dimension == 3;

    HydrostaticResult r;
    r.snapshots = int(snapshots.size());
    struct Sums { double p = 0, x = 0, y = 0, z = 0; int count = 0; };
    std::unordered_map<std::int64_t, Sums> byId;
    double zTop = -1e300;
    for (std::size_t s = 0; s < snapshots.size(); ++s)
    {
        const ParticleSet& f = snapshots[s];
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            const dvec& x = f.x[i];
            if (!(x.x > lo.x && x.x < hi.x && x.z > lo.z && (!threeD || (x.y > lo.y && x.y < hi.y)))) ++r.outside;
            if (s + 1 == snapshots.size()) zTop = std::max(zTop, x.z);
            Sums& m = byId[f.id[i]];
            m.p += f.p[i];
            m.x += x.x;
            m.y += x.y;
            m.z += x.z;
            ++m.count;
        }
    }
    const double zBed = lo.z;
    r.H = zTop + 0.5 * in.dx - zBed;
    const double pScale = in.rho0 * in.g * r.H;
    double sum2 = 0;
    for (const auto& [id, m] : byId)
    {
        (void)id;
        if (m.count < r.snapshots) continue;
        const double x = m.x / m.count, y = m.y / m.count, z = m.z / m.count - zBed;
        if (x < lo.x + in.margin || x > hi.x - in.margin || z < in.margin || z > r.H - in.margin) continue;
        if (threeD && (y < lo.y + in.margin || y > hi.y - in.margin)) continue;
        const double e = m.p / m.count - in.rho0 * in.g * (r.H - z);
        sum2 += e * e;
        ++r.compared;
    }
    if (r.compared == 0)
        throw FatalError("hydrostaticPressure: no fluid particle lies " + std::to_string(in.margin)
                         + " m or more from the walls, the bed and the surface");
    r.rmsError = std::sqrt(sum2 / double(r.compared)) / pScale;
    return r;
}
} // namespace validation
} // namespace sphFoam
