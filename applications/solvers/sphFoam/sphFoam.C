// sphFoam: weakly compressible SPH solver for free-surface and open-channel flow.
// Reads the case (system/, constant/, the start time folder), steps to endTime
// on the chosen back end, writes time folders and VTK.
#include "CpuBackendFactory.H"
#include "error/error.H"
#include "log/Banner.H"
#include "solver/SphRun.H"

int main(int argc, char** argv)
{
    using namespace sphFoam;
    return runApplication(argc, argv, "sphFoam",
        "Weakly compressible SPH solver (TVD-RK3, Lennard-Jones walls) for free-surface flow.",
        [](ArgList& args) {
            args.addOption("backend", "cpu", "back end: cpu (default; the CUDA back end is not built yet)");
        },
        [](const ArgList& args) {
            if (args.found("backend") && args.option("backend") != "cpu")
                throw FatalError("sphFoam: -backend '" + args.option("backend") + "': valid back ends are: cpu");
            runSph(args, makeCpuBackend);
            return 0;
        });
}
