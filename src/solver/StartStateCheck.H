// Do the start time's particles belong to this case's constant/domain? Every
// particle blockParticles makes has the mass rho0 dx^d. A case regenerated
// with another dx (or given another rho0) after a later time was written,
// then run with startFrom latestTime, would start from that time's old
// particles with the new dx: a kernel of the wrong size, silently (seen: the
// dam break at dx 0.04 continued with dx 0.03 and ran). sphFoam refuses it.
#pragma once

#include <filesystem>

namespace sphFoam
{
struct ParticleSet;
struct SceneParameters;

//- FatalError, naming the time folder, the mass found and the dx and rho0
//  it stands for, when the fluid's masses are not rho0 dx^d (relative 1e-3).
void checkParticleMasses(const ParticleSet& fluid, const SceneParameters& scene, const std::filesystem::path& timeDir);
} // namespace sphFoam
