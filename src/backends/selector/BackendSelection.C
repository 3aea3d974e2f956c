#include "BackendSelection.H"

#include "CpuBackendFactory.H"
#if defined(SPHFOAM_HAVE_CUDA)
#include "CudaBackendFactory.H"
#endif

#include "case/SceneParameters.H"
#include "error/error.H"

#include <algorithm>
#include <iostream>
#include <memory>

namespace sphFoam
{
bool cudaBackendBuilt()
{
#if defined(SPHFOAM_HAVE_CUDA)
    return true;
#else
    return false;
#endif
}

std::string bindRankToDevice(int localRank)
{
#if defined(SPHFOAM_HAVE_CUDA)
    if (cudaDeviceCount() == 0) return "";
    useCudaDevice(localRank);
    return cudaDeviceName();
#else
    (void)localRank;
    return "";
#endif
}

void checkBackendName(const std::string& name)
{
    const auto& valid = SceneParameters::backends();
    if (std::find(valid.begin(), valid.end(), name) == valid.end())
        throw FatalError("back end '" + name + "': valid back ends are: cpu, cuda, auto");
}

std::string resolveBackend(const std::string& requested, const SceneParameters& scene, std::string* note)
{
    checkBackendName(requested);
    if (requested == "cpu") return "cpu";
#if defined(SPHFOAM_HAVE_CUDA)
    std::string why;
    const bool supported = cudaSupports(scene, &why);
    const int devices = cudaDeviceCount();
    if (requested == "cuda")
    {
        if (!supported) throw FatalError("back end cuda: " + why);
        if (devices == 0) throw FatalError("back end cuda: no CUDA device found (cudaGetDeviceCount = 0)");
        return "cuda";
    }
    if (devices == 0)
    {
        if (note) *note = "backend auto: no CUDA device, running on the cpu";
        return "cpu";
    }
    if (!supported)
    {
        if (note) *note = "backend auto: " + why + "; running on the cpu";
        return "cpu";
    }
    if (note) *note = "backend auto: CUDA device " + cudaDeviceName();
    return "cuda";
#else
    (void)scene;
    if (requested == "cuda")
        throw FatalError("back end cuda: this sphFoam was built without CUDA (CMake found no CUDA compiler, or "
                         "SPHFOAM_CUDA=OFF); valid here: cpu, auto");
    if (note) *note = "backend auto: built without CUDA, running on the cpu";
    return "cpu";
#endif
}

BackendFactory selectBackend(const std::string& requested)
{
    // A parallel run builds its rank's back end anew at every rebalance: the
    // choice is said once (and again only if it changes).
    auto said = std::make_shared<std::string>();
    return [requested, said](const SceneParameters& scene, const ParticleSet& fluid, const ParticleSet& boundary)
        -> std::unique_ptr<Backend>
    {
        const std::string asked = requested.empty() ? scene.backend : requested;
        std::string note;
        const std::string chosen = resolveBackend(asked, scene, &note);
#if defined(SPHFOAM_HAVE_CUDA)
        if (chosen == "cuda" && asked == "cuda") note = "backend cuda: CUDA device " + cudaDeviceName();
#endif
        if (!note.empty() && note != *said) std::cout << note << std::endl;
        *said = note;
#if defined(SPHFOAM_HAVE_CUDA)
        if (chosen == "cuda") return makeCudaBackend(scene, fluid, boundary);
#endif
        return makeCpuBackend(scene, fluid, boundary);
    };
}
} // namespace sphFoam
