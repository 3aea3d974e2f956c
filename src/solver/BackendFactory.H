// How the time loop gets its back end without naming one: the application
// (sphFoam's backend selection, a parallel rank's ParallelBackend) passes a
// factory; the decorators (OpenBoundaryBackend) make their local back end
// with it.
#pragma once

#include "Backend.H"

#include <functional>
#include <memory>

namespace sphFoam
{
class ParticleSet;
struct SceneParameters;

using BackendFactory =
    std::function<std::unique_ptr<Backend>(const SceneParameters&, const ParticleSet&, const ParticleSet&)>;
} // namespace sphFoam
