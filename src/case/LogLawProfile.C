#include "LogLawProfile.H"

#include "dictionary/Dictionary.H"

#include <algorithm>
#include <cmath>

namespace sphFoam
{
double LogLawProfile::u(double z) const
{
    return std::max(0.0, a * std::log(std::max(z - bed, 1e-12) / ks) + b);
}

LogLawProfile LogLawProfile::read(const Dictionary& p)
{
    p.getWord("type", {"logLaw"});
    LogLawProfile l;
    l.a = p.get<double>("a");
    l.b = p.get<double>("b");
    l.ks = p.getCheck<double>("ks", [](double v) { return v > 0; }, "a positive roughness height (m)");
    l.bed = p.getOrDefault<double>("bed", 0.0);
    return l;
}
} // namespace sphFoam
