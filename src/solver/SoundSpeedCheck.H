// Is the speed of sound fast enough for the flow? Weakly compressible SPH
// keeps the density within ~(U/cs)^2 of rho0 only while cs is well above the
// flow's speeds: the usual rule is cs >= 10 max|U| (1 % density error; the
// channel design takes cs = 10 V, the dam break 63 m/s for a 0.6 m column).
// A cs below 5 times the flow's speed scale at the start is warned of: the
// run goes on (a user may want it), but it says what it risks.
#pragma once

#include <string>

namespace sphFoam
{
struct ParticleSet;
struct SceneParameters;

//- The flow's speed scale at the start: the fastest fluid particle, or the
//  free fall sqrt(2 |g| H) of the water's height H along g (a dam break
//  starts at rest), whichever is larger.
double flowSpeedScale(const SceneParameters& scene, const ParticleSet& fluid);

//- A warning (one paragraph, ending in a newline) when cs < 5 x
//  flowSpeedScale; empty otherwise.
std::string soundSpeedWarning(const SceneParameters& scene, const ParticleSet& fluid);
} // namespace sphFoam
