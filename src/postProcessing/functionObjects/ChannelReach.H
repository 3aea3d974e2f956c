// The reach of a channel that the openChannel and wallShear functions
// analyse: `reach (x0 x1);` of their dictionary, else the whole domain of a
// periodic channel, else (an inlet/outlet channel) from a quarter of the way
// to the outlet to 10 % before it. Only fluid particles count (an inlet's
// buffer never does).
#pragma once

#include "ParticleSet.H"

namespace sphFoam
{
class Dictionary;
struct SceneParameters;

struct ChannelReach
{
    double x0 = 0, x1 = 0;
    bool wholeDomain = true;   //!< no reach: nothing filtered by x

    //- FatalIOError at `reach` unless two positions x0 < x1.
    static ChannelReach read(const Dictionary& dict, const SceneParameters& scene);
    //- The fluid particles within the reach.
    ParticleSet fluidIn(const ParticleSet& f) const;
    //- Its length: x1 - x0, or the domain's along x.
    double length(const SceneParameters& scene) const;
};
} // namespace sphFoam
