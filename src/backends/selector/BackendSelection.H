// Which back end a run gets: `backend cpu | cuda | auto;` in system/sphSchemes
// (SceneParameters::backend, default auto), overridden by sphFoam's -backend.
//   cpu   the OpenMP back end
//   cuda  the CUDA back end; FatalError when it is not built (no CUDA compiler at
//         build time), there is no device, or the case's options are not compiled
//         for the GPU (the message names the compiled ones)
//   auto  cuda when it is built, a device is there and the case's options are
//         compiled for it; cpu otherwise, with a log line saying why
#pragma once

#include "solver/BackendFactory.H"

#include <string>

namespace sphFoam
{
//- True when this build has the CUDA back end.
bool cudaBackendBuilt();

//- A parallel run's rank local to its node: take GPU localRank % count as its
//  device (nothing without CUDA or a device). Returns the device's name or "".
std::string bindRankToDevice(int localRank);

//- FatalError unless name is cpu, cuda or auto.
void checkBackendName(const std::string& name);

//- "cpu" or "cuda" for a request (cpu | cuda | auto) and a scene; *note says
//  why auto chose as it did. Throws FatalError for an unknown name, and for
//  cuda when it cannot run the scene.
std::string resolveBackend(const std::string& requested, const SceneParameters& scene, std::string* note = nullptr);

//- The factory for the TimeLoop: requested = "" takes the scene's backend entry.
//  Logs the choice.
BackendFactory selectBackend(const std::string& requested);
} // namespace sphFoam
