// The scene as the run's log states it before the time loop starts: sizes,
// schemes, the integrator, inlet and outlet, each patch's wall model and
// friction, and the back end's instantiation.
#pragma once

#include <cstddef>

namespace sphFoam
{
class Backend;
class Integrator;
struct SceneParameters;

void printScene(const SceneParameters& scene, const Backend& backend, const Integrator& integrator,
                std::size_t nFluid, std::size_t nBoundary);
} // namespace sphFoam
