#include "SphRun.H"

#include "AsyncWriter.H"
#include "Integrator.H"
#include "OpenBoundaryBackend.H"
#include "FunctionObject.H"
#include "case/ParticleFields.H"
#include "RunTimeGuards.H"

#include "error/RunTimeGuardError.H"

#include "Time/Time.H"
#include "argList/ArgList.H"
#include "dictionary/Dictionary.H"
#include "log/Banner.H"
#include "timeFolders/TimeFolderReader.H"
#include "timeFolders/TimeFolderWriter.H"
#include "vtk/VtkSeriesWriter.H"

#include <omp.h>
#include <csignal>
#include <deque>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace sphFoam
{
namespace
{
//- SIGINT/SIGTERM: write the current time and stop, as OpenFOAM's writeNow.
volatile std::sig_atomic_t stopSignal = 0;
extern "C" void onStopSignal(int sig) { stopSignal = sig; }

void printScene(const SceneParameters& s, const Backend& b, const Integrator& integ, std::size_t nFluid,
                std::size_t nBoundary)
{
    std::cout << "Scene\n"
              << "    dimension " << s.dimension << ", dx " << s.dx << " m, dxc " << s.dxc << " m, h " << s.h()
              << " m (hdx " << s.hdx << ")\n"
              << "    fluid particles " << nFluid << ", boundary particles " << nBoundary << "\n"
              << "    kernel " << s.kernel << " (support " << s.support() << " m), integrator " << integ.name()
              << " (" << integ.evaluationsPerStep() << " force evaluations a step), CFL " << s.CFL << "\n"
              << "    viscosity " << s.viscosity << " ";
    s.describeViscosity(std::cout);
    std::cout << ", density diffusion " << s.densityDiffusion;
    if (s.densityDiffusion != "none") std::cout << " delta " << s.delta;
    if (s.relaxDuration > 0)
        std::cout << "\n    damped start: velocities relax over " << s.relaxTimeScale << " s until t = " << s.relaxDuration << " s";
    std::cout << "\n    rho0 " << s.rho0 << " cs " << s.cs << " gamma " << s.gamma << ", g (" << s.g.x << " "
              << s.g.y << " " << s.g.z << ")\n    periodic";
    const char* axes = "xyz";
    bool any = false;
    for (int a = 0; a < 3; ++a) if (s.periodic[a]) { std::cout << " " << axes[a]; any = true; }
    if (!any) std::cout << " none";
    std::cout << "\n";
    if (s.hasInlet)
    {
        std::cout << "    inlet at x = " << s.inlet.x << " m: ";
        if (s.inlet.logLaw)
            std::cout << "log law a " << s.inlet.profile.a << " m/s, b " << s.inlet.profile.b << " m/s, ks "
                      << s.inlet.profile.ks << " m";
        else
            std::cout << s.inlet.velocity << " m/s";
        std::cout << ", layers z " << s.inlet.zMin << " to " << s.inlet.zMax << " m (q = " << inflowRate(s)
                  << " m^2/s), a buffer of " << bufferColumnsFor(s)
                  << " columns upstream (counted in the fluid above)\n";
    }
    if (s.hasOutlet) std::cout << "    outlet at x = " << s.outlet.x << " m: the fluid past it leaves\n";
    for (const auto& p : s.patches)
    {
        std::cout << "    patch " << p.name << ": " << p.type << " d0 " << p.d0 << " p1 " << p.p1 << " p2 " << p.p2
                  << " r0 " << p.r0;
        if (p.friction)
            std::cout << ", Boundary Friction Force C_rough " << p.Crough << " (within "
                      << (p.frictionRange == "kernel" ? "the kernel support" : "r0") << ")";
        std::cout << "\n";
    }
    std::cout << "    instantiation " << b.name() << ", " << omp_get_max_threads() << " thread(s), precision "
              << realName() << "\n"
              << std::endl;
}
} // namespace

RunSummary runSph(const ArgList& args, const BackendFactory& factory)
{
    RunOptions options;
    options.caseDir = args.caseDir();
    return runSph(args, factory, options);
}

RunSummary runSph(const ArgList& args, const BackendFactory& factory, const RunOptions& options)
{
    const auto& caseDir = options.caseDir;
    Time time(caseDir);
    SceneParameters scene = SceneParameters::read(caseDir);

    const std::string start = time.startTimeName();
    std::cout << "Create time: " << time.describe() << "\n" << std::endl;
    std::cout << "Reading particles from " << start << "/lagrangian" << std::endl;
    ParticleSet fluid = readParticles(caseDir, start, "fluid");
    ParticleSet boundary = readParticles(caseDir, start, "boundary");
    for (int patch : boundary.patch)
        if (patch < 0 || patch >= int(scene.patches.size()))
            throw FatalError((caseDir / start / "lagrangian/boundary/patch").string() + ": patch id "
                             + std::to_string(patch) + " is not one of the " + std::to_string(scene.patches.size())
                             + " patches of constant/domain");
    if (fluid.empty()) throw FatalError((caseDir / start).string() + ": no fluid particles");

    auto integrator = Integrator::New(scene.integrator, scene.verletEulerInterval);
    std::unique_ptr<Backend> backend = scene.openBoundaries()
                                     ? std::make_unique<OpenBoundaryBackend>(scene, fluid, boundary, factory, options.maxOverRanks)
                                     : factory(scene, fluid, boundary);
    // Verlet's previous velocity and density, where the start time has them
    // (written by a Verlet run): the restart then steps as the run that wrote it.
    bool previousState = false;
    if (integrator->usesPreviousState())
    {
        const io::FieldSet f = io::readCloud(caseDir, start, "fluid");
        const auto U0 = f.vectors.find("Uprev");
        const auto rho0 = f.scalars.find("rhoPrev");
        if (U0 != f.vectors.end() && rho0 != f.scalars.end())
        {
            std::vector<rvec> u(U0->second.size());
            std::vector<real> r(rho0->second.size());
            for (std::size_t i = 0; i < u.size(); ++i) u[i] = rvec(U0->second[i]);
            for (std::size_t i = 0; i < r.size(); ++i) r[i] = real(rho0->second[i]);
            previousState = backend->uploadPrevious(fluid.id, u, r);
        }
        else if (U0 != f.vectors.end() || rho0 != f.scalars.end())
            throw FatalError((caseDir / start / "lagrangian/fluid").string() + ": field '"
                             + (U0 != f.vectors.end() ? "rhoPrev" : "Uprev") + "' is missing (Verlet's previous state "
                             "is Uprev and rhoPrev together)");
    }
    integrator->start(time.timeIndex(), previousState);
    printScene(scene, *backend, *integrator, fluid.size(), boundary.size());
    if (integrator->usesPreviousState())
        std::cout << (previousState ? "Verlet: the previous step's velocity and density read from " + start
                                            + " (Uprev, rhoPrev): the run goes on as the one that wrote them\n"
                                    : "Verlet: no previous state taken from " + start
                                          + " (no Uprev, rhoPrev there, or a back end that does not take them): the "
                                            "first step is an Euler step\n")
                  << std::endl;

    // Function objects are read with the case, so that sphFoam -dry-run checks
    // them too (a dry run opens no table).
    std::vector<std::unique_ptr<FunctionObject>> functions;
    if (options.functionObjects && !args.found("noFunctionObjects"))
    {
        FunctionObjectContext context{options.functionObjectDir.empty() ? caseDir : options.functionObjectDir, start,
                                      scene.dimension, scene.lower, scene.upper, scene.periodic};
        context.sumOverRanks = options.sumOverRanks;
        context.writesTables = options.writesTables && !args.dryRun();
        functions = readFunctionObjects(time.controlDict(), context);
    }

    RunSummary summary;
    if (args.dryRun())
    {
        std::cout << "-dry-run: case read and checked; nothing run or written" << std::endl;
        return summary;
    }

    const io::StreamFormat format = time.binary() ? io::StreamFormat::binary : io::StreamFormat::ascii;
    io::VtkSeriesWriter vtk(caseDir, time.value());
    // The static boundary goes into VTK once: blockParticles (or an earlier run) may have written it.
    bool boundaryVtkWritten = std::filesystem::exists(vtk.pvdFile("boundary"));

    // Files of one time (and its VTK, and the time folders purgeWrite drops).
    // On the writer's thread for the loop's writes: only what the call is
    // given and vtk (used by one write at a time) are touched.
    // Verlet's previous state (Uprev, rhoPrev) goes into the time folder, not VTK.
    struct Previous
    {
        std::vector<rvec> U;
        std::vector<real> rho;
    };
    auto writeFiles = [&](const ParticleSet& out, const std::string& name, const io::TimeInfo& info, int precision,
                          bool withVtk, const std::deque<std::string>& purge, const Previous& previous = Previous()) {
        io::CloudMap clouds{{"fluid", fluidFields(out, scene.hasInlet)}, {"boundary", boundaryFields(boundary)}};
        if (!previous.U.empty() && previous.U.size() == out.size())
        {
            io::FieldSet& f = clouds.at("fluid");
            std::vector<dvec>& U0 = f.vectors["Uprev"];
            std::vector<double>& rho0 = f.scalars["rhoPrev"];
            U0.resize(out.size());
            rho0.resize(out.size());
            for (std::size_t i = 0; i < out.size(); ++i)
            {
                U0[i] = dvec(previous.U[i].x, previous.U[i].y, previous.U[i].z);
                rho0[i] = double(previous.rho[i]);
            }
        }
        io::writeTimeFolder(caseDir, name, info, clouds, format, precision);
        if (withVtk)
        {
            clouds.at("fluid").vectors.erase("Uprev");
            clouds.at("fluid").scalars.erase("rhoPrev");
            if (boundaryVtkWritten) clouds.erase("boundary");
            vtk.write(info.value, info.index, clouds);
            boundaryVtkWritten = true;
            for (const auto& old : purge) std::filesystem::remove_all(caseDir / old);
        }
        std::cout << ("    wrote " + name + "\n") << std::flush;
    };
    AsyncWriter writer;   // after what its writes use: it finishes them before they go
    auto timeInfo = [&](double t, long index) { return io::TimeInfo{t, index, time.deltaT(), time.deltaT0()}; };

    // Run-time guards: the state is checked every few steps and at writes; the
    // last state that passed is kept, to be written when a guard trips.
    const RunTimeGuards guards = RunTimeGuards::read(time.controlDict());
    ParticleSet lastGood = fluid;
    double lastGoodTime = time.value();
    long lastGoodIndex = time.timeIndex();
    double firstDeltaT = 0;
    auto trip = [&](const std::string& what) {
        std::cout << "\nRun-time guard tripped at time " << time.timeName() << ", step " << time.timeIndex() << std::endl;
        writer.wait();
        writeFiles(lastGood, time.timeName(lastGoodTime), timeInfo(lastGoodTime, lastGoodIndex), time.writePrecision(),
                   false, {});
        throw RunTimeGuardError("at time " + time.timeName() + " (step " + std::to_string(time.timeIndex()) + "): " + what
                                + "\nThe last good state (time " + time.timeName(lastGoodTime)
                                + ") is kept as a time folder; restart from it with a smaller CFL or deltaT.");
    };
    ParticleSet current;
    // Time spent bringing the state to the host (checks, writes, function
    // objects): reported apart from the stepping.
    struct HostTimer
    {
        double& total;
        double start = elapsedClockTime();
        ~HostTimer() { total += elapsedClockTime() - start; }
    };
    auto checkState = [&]() {
        const HostTimer timer{summary.hostSeconds};
        backend->download(current);
        const std::string problem = guards.check(current, scene.rho0, scene.lower, scene.upper, scene.periodic.data(),
                                                 scene.dimension);
        if (!problem.empty()) trip(problem);
        lastGood = current;
        lastGoodTime = time.value();
        lastGoodIndex = time.timeIndex();
    };
    auto write = [&]() {
        checkState();
        const HostTimer timer{summary.hostSeconds};
        const std::string name = time.timeName();
        const io::TimeInfo info = timeInfo(time.value(), time.timeIndex());
        Previous previous;
        if (integrator->usesPreviousState() && !backend->downloadPrevious(previous.U, previous.rho))
            previous = Previous();
        writer.submit([&, state = current, name, info, precision = time.writePrecision(), purge = time.recordWrite(name),
                       previous = std::move(previous)]() {
            writeFiles(state, name, info, precision, true, purge, previous);
        });
    };

    const double h = scene.h();
    const double dtModel = scene.modelTimeStep();   // the laminar viscosity's bound (1e300: none)
    auto chooseDt = [&](const StepLimits& limits) {
        const double dt = time.adjustTimeStep() ? stableTimeStep(limits, h, scene.cs, scene.CFL, dtModel)
                                                : time.controlDict().get<double>("deltaT");
        if (!(dt > 0 && dt < 1e300)) trip("time step " + std::to_string(dt) + ": non-finite accelerations");
        if (firstDeltaT == 0) firstDeltaT = dt;
        if (time.adjustTimeStep())
        {
            const std::string collapse = guards.checkDeltaT(dt, firstDeltaT);
            if (!collapse.empty()) trip(collapse);
        }
        time.setDeltaT(dt);
        return time.deltaT();
    };

    ParticleSet sampled;
    auto runFunctions = [&]() {
        const HostTimer timer{summary.hostSeconds};
        bool downloaded = false;
        for (auto& f : functions)
        {
            if (!f->due(time.value())) continue;
            if (!downloaded) { backend->download(sampled); downloaded = true; }
            f->sample(time.value(), sampled);
        }
        bool stop = false;
        for (auto& f : functions)
            if (f->stopRequested())
            {
                std::cout << f->reason() << std::endl;
                stop = true;
                break;
            }
        // Every rank of a parallel run stops at the same step (their samples
        // are reduced over the ranks, so they agree; this makes it certain).
        if (!functions.empty() && options.maxOverRanks) stop = options.maxOverRanks(stop ? 1.0 : 0.0) > 0;
        return stop;
    };
    runFunctions();

    const double logInterval = time.controlDict().getOrDefault<double>("logInterval", 5.0);
    const double loopStart = elapsedClockTime();
    summary.hostSeconds = 0;   // the time loop's share only (not the start's function objects)
    double lastLog = loopStart;
    long lastLogStep = 0;
    std::cout << "Starting time loop\n" << std::endl;

    StepLimits lastLimits;   //!< of the last step that read them
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    while (time.running())
    {
        // By the global step index (restored on restart), so that a restarted run
        // reorders at the same steps as one that went through.
        if (time.timeIndex() > 0 && time.timeIndex() % scene.reorderInterval == 0) backend->reorder();
        backend->beginStep();
        // A fixed dt needs no limits: they are read (a wait on the device for
        // the CUDA back end) only every guard interval, for the log.
        const bool readLimits = time.adjustTimeStep() || backend->needsStepLimits()
                             || summary.steps % guards.interval == 0;
        const StepLimits limits = integrator->advance(*backend, chooseDt, readLimits);
        if (readLimits) lastLimits = limits;
        if (time.value() < scene.relaxDuration) backend->scaleVelocity(std::exp(-time.deltaT() / scene.relaxTimeScale));
        ++time;
        ++summary.steps;
        summary.pairs += limits.pairs;

        const double now = elapsedClockTime();
        if (now - lastLog >= logInterval || !time.running())
        {
            const double rate = double(summary.steps - lastLogStep) / std::max(now - lastLog, 1e-9);
            const double simRate = (time.value() - time.startTime()) / std::max(now - loopStart, 1e-9);
            const double eta = simRate > 0 ? (time.endTime() - time.value()) / simRate : 0;
            std::cout << "Time = " << time.timeName() << "  deltaT = " << std::setprecision(4) << time.deltaT()
                      << "  steps/s = " << std::setprecision(3) << rate << "  max|U| = " << lastLimits.maxSpeed
                      << "  ETA " << std::fixed << std::setprecision(0) << eta << " s" << std::defaultfloat
                      << std::setprecision(6) << std::endl;
            if (const std::size_t out = backend->countOutside())
                std::cout << "    warning: " << out << " fluid particles outside the domain" << std::endl;
            lastLog = now;
            lastLogStep = summary.steps;
        }

        const bool stop = runFunctions();
        const bool signalled = stopSignal != 0;
        if (signalled)
            std::cout << "\nCaught signal " << int(stopSignal) << ": writing time " << time.timeName() << " and stopping"
                      << std::endl;
        if (time.writeTime() || stop || signalled)
        {
            write();
            backend->written();
            time.readIfModified();
        }
        else if (summary.steps % guards.interval == 0)
            checkState();
        if (stop || signalled) break;
    }

    {
        const HostTimer timer{summary.hostSeconds};
        writer.wait();   // the last write on disk before the run reports
    }
    summary.pairs += backend->takeUnreportedPairs();
    summary.loopSeconds = elapsedClockTime() - loopStart;
    std::cout << "\nSteps " << summary.steps << ", pair interactions " << summary.pairs << " in "
              << summary.loopSeconds << " s: " << std::setprecision(4) << summary.gpips() << " GPIPS" << std::endl;
    std::cout << "    of which output, guard checks and function objects " << std::setprecision(6) << summary.hostSeconds
              << " s; stepping alone " << summary.loopSeconds - summary.hostSeconds << " s: " << std::setprecision(4)
              << summary.steppingGpips() << " GPIPS" << std::endl;
    return summary;
}
} // namespace sphFoam
