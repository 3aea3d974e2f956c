// sphFoam: weakly compressible SPH solver for free-surface and open-channel flow.
// Reads the case (system/, constant/, the start time folder), steps to endTime
// on the chosen back end, writes time folders and VTK.
#include "BackendSelection.H"
#include "error/error.H"
#include "log/Banner.H"
#include "solver/SphRun.H"

int main(int argc, char** argv)
{
    using namespace sphFoam;
    return runApplication(argc, argv, "sphFoam",
        "Weakly compressible SPH solver (TVD-RK3, Lennard-Jones walls) for free-surface flow.",
        [](ArgList& args) {
            args.addOption("backend", "cpu|cuda|auto",
                           "back end (overrides sphSchemes' backend; default auto: the GPU when there is one)");
        },
        [](const ArgList& args) {
            const std::string requested = args.found("backend") ? args.option("backend") : "";
            if (!requested.empty()) checkBackendName(requested);
            runSph(args, selectBackend(requested));
            return 0;
        });
}
