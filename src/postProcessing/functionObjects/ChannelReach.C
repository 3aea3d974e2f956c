#include "ChannelReach.H"

#include "case/SceneParameters.H"
#include "dictionary/Dictionary.H"

namespace sphFoam
{
ChannelReach ChannelReach::read(const Dictionary& dict, const SceneParameters& scene)
{
    ChannelReach r;
    if (dict.found("reach"))
    {
        const auto x = dict.get<std::vector<double>>("reach");
        if (x.size() != 2 || !(x[1] > x[0])) dict.fatalExpects("reach", "two positions (x0 x1) in m with x0 < x1");
        r.x0 = x[0];
        r.x1 = x[1];
        r.wholeDomain = false;
    }
    else if (scene.hasInlet && scene.hasOutlet)
    {
        const double L = scene.outlet.x - scene.inlet.x;
        r.x0 = scene.inlet.x + 0.25 * L;
        r.x1 = scene.outlet.x - 0.1 * L;
        r.wholeDomain = false;
    }
    return r;
}

ParticleSet ChannelReach::fluidIn(const ParticleSet& f) const
{
    ParticleSet out(f.name);
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f.patch[i] == ParticleSet::fluidPatch && (wholeDomain || (f.x[i].x >= x0 && f.x[i].x < x1)))
            out.push_back(f.particle(i));
    return out;
}

double ChannelReach::length(const SceneParameters& scene) const
{
    return wholeDomain ? scene.upper.x - scene.lower.x : x1 - x0;
}
} // namespace sphFoam
