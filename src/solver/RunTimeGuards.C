#include "RunTimeGuards.H"

#include "dictionary/Dictionary.H"

#include <cmath>
#include <sstream>

namespace sphFoam
{
RunTimeGuards RunTimeGuards::read(const Dictionary& controlDict)
{
    RunTimeGuards g;
    const Dictionary* d = controlDict.findDict("guards");
    if (!d)
    {
        if (controlDict.found("guards")) controlDict.fatalExpects("guards", "a sub-dictionary { densityBand 0.3; ... }");
        return g;
    }
    if (d->found("densityBand"))
        g.densityBand = d->getCheck<double>("densityBand", [](double v) { return v > 0 && v < 1; }, "a fraction in (0, 1)");
    if (d->found("maxOutside"))
        g.maxOutside = d->getCheck<double>("maxOutside", [](double v) { return v >= 0 && v <= 1; }, "a fraction in [0, 1]");
    if (d->found("minDeltaTRatio"))
        g.minDeltaTRatio = d->getCheck<double>("minDeltaTRatio", [](double v) { return v > 0 && v < 1; }, "a ratio in (0, 1)");
    if (d->found("interval"))
        g.interval = d->getCheck<int>("interval", [](int v) { return v > 0; }, "a positive number of steps");
    return g;
}

namespace
{
//- True only for a finite value inside [lo, hi] (false for NaN).
bool inside(double v, double lo, double hi)
{
    return v >= lo && v <= hi;
}
}

GuardReport RunTimeGuards::check(const ParticleSet& fluid, double rho0, const dvec& lower, const dvec& upper,
                                 const bool periodic[3], int dimension) const
{
    std::ostringstream os;
    int reported = 0;
    std::size_t bad = 0, outside = 0;
    const double big = 1e30;
    for (std::size_t i = 0; i < fluid.size(); ++i)
    {
        const dvec& x = fluid.x[i];
        const rvec& u = fluid.U[i];
        const double rho = fluid.rho[i];
        std::string what;
        if (!inside(x.x, -big, big) || !inside(x.y, -big, big) || !inside(x.z, -big, big)
            || !inside(u.x, -big, big) || !inside(u.y, -big, big) || !inside(u.z, -big, big) || !inside(rho, -big, big))
            what = "non-finite position, velocity or density";
        else if (!inside(rho, rho0 * (1 - densityBand), rho0 * (1 + densityBand)))
            what = "density " + std::to_string(rho) + " outside rho0 (1 +- " + std::to_string(densityBand) + ")";
        if (!what.empty())
        {
            ++bad;
            if (reported++ < 5)
                os << "\n    particle " << fluid.id[i] << " at (" << x.x << " " << x.y << " " << x.z << "): " << what;
            continue;
        }
        for (int a = 0; a < 3; ++a)
        {
            if (periodic[a] || (dimension == 2 && a == 1)) continue;
            if (!inside(x[a], lower[a], upper[a])) { ++outside; break; }
        }
    }
    std::string msg;
    if (bad) msg = std::to_string(bad) + " fluid particle(s) with invalid state:" + os.str();
    const double fraction = fluid.size() ? double(outside) / double(fluid.size()) : 0;
    if (outside && fraction > maxOutside)
        msg += (msg.empty() ? "" : "\n") + std::to_string(outside) + " fluid particle(s) (" + std::to_string(100 * fraction)
             + " %) left the domain (guards maxOutside " + std::to_string(maxOutside) + ")";
    return GuardReport{msg, bad > 0};
}

std::string RunTimeGuards::checkDeltaT(double deltaT, double firstDeltaT) const
{
    if (deltaT >= minDeltaTRatio * firstDeltaT) return "";
    std::ostringstream os;
    os << "time step " << deltaT << " s collapsed below " << minDeltaTRatio << " of the first step (" << firstDeltaT
       << " s): the flow is blowing up";
    return os.str();
}
} // namespace sphFoam
