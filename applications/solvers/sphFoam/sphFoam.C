// sphFoam: weakly compressible SPH solver for free-surface and open-channel flow.
// Reads the case (system/, constant/, the start time folder), steps to endTime
// on the chosen back end, writes time folders and VTK.
//   mpirun -np N sphFoam -parallel   a case split by decomposePar, one rank a
//                                    processor folder (src/parallel/mpi)
#include "BackendSelection.H"
#include "error/error.H"
#include "log/Banner.H"
#include "solver/TimeLoop.H"

#ifdef SPHFOAM_HAVE_MPI
#include "Mpi.H"
#include "ParallelRun.H"
#endif

#include <cstring>
#include <iostream>

namespace
{
//- Is -parallel among the arguments? (MPI starts before the arguments are parsed,
//  so that only rank 0 prints the banner.)
bool parallelRequested(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "-parallel") == 0) return true;
    return false;
}
} // namespace

int main(int argc, char** argv)
{
    using namespace sphFoam;
    const bool parallel = parallelRequested(argc, argv);
#ifdef SPHFOAM_HAVE_MPI
    std::streambuf* quiet = nullptr;
    if (parallel)
    {
        mpi::init(argc, argv);
        if (mpi::rank() > 0) quiet = std::cout.rdbuf(nullptr);   // rank 0 logs
    }
#endif
    const int rc = runApplication(argc, argv, "sphFoam",
        "Weakly compressible SPH solver (TVD-RK3, Lennard-Jones walls) for free-surface flow.",
        [](ArgList& args) {
            args.addOption("backend", "cpu|cuda|auto",
                           "back end (overrides sphSchemes' backend; default auto: the GPU when there is one)");
            args.addBoolOption("parallel", "run the processor folders of a case split by decomposePar on MPI ranks "
                                           "(mpirun -np N sphFoam -parallel)");
        },
        [](const ArgList& args) {
            const std::string requested = args.found("backend") ? args.option("backend") : "";
            if (!requested.empty()) checkBackendName(requested);
            if (args.found("parallel"))
            {
#ifdef SPHFOAM_HAVE_MPI
                return runParallel(args);
#else
                throw FatalError("sphFoam -parallel: this build has no MPI (install libopenmpi-dev, "
                                 "etc/installDependencies, and rebuild)");
#endif
            }
            TimeLoop(args, selectBackend(requested)).run();
            return 0;
        });
#ifdef SPHFOAM_HAVE_MPI
    if (parallel)
    {
        if (quiet) std::cout.rdbuf(quiet);
        // One rank's error must end them all: the others wait in a collective.
        if (rc != 0 && mpi::size() > 1) mpi::abort(rc);
        mpi::finalize();
    }
#endif
    (void)parallel;
    return rc;
}
