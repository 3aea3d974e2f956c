// postProcess -func hydrostaticPressure [-time RANGES] [-margin m]: the
// interior pressure of still water against rho0 g (H - z), averaged over the
// selected times (the latest alone when no -time is given), HydrostaticPressure.H.
// Writes postProcessing/hydrostaticPressure/<last time>/summary.dat.
#include "postProcessFunctions.H"

#include "HydrostaticPressure.H"
#include "SummaryText.H"

#include "error/error.H"
#include "postProcessing/TableFile.H"
#include "case/ParticleFields.H"
#include "case/SceneParameters.H"
#include "util/AtomicFile.H"

#include <cmath>
#include <iostream>

namespace sphFoam
{
int postProcessFunctions::hydrostaticPressure(const ArgList& args)
{
    const auto caseDir = args.caseDir();
    const SceneParameters scene = SceneParameters::read(caseDir);
    auto times = selectedTimes(args, caseDir);
    if (!args.found("time")) times = {times.back()};
    validation::HydrostaticInputs in;
    in.rho0 = scene.rho0;
    in.g = std::sqrt(magSqr(scene.g));
    if (!(scene.g.z < 0) || std::abs(scene.g.x) + std::abs(scene.g.y) > 1e-12 * in.g)
        throw FatalError("hydrostaticPressure: constant/g must point straight down z");
    in.dx = scene.dx;
    in.dimension = scene.dimension;
    in.margin = 5 * scene.dx;
    if (args.found("margin"))
    {
        in.margin = std::stod(args.option("margin"));
        if (!(in.margin >= 0)) throw FatalError("postProcess: -margin must be a length >= 0 (m), got " + args.option("margin"));
    }
    if (args.dryRun())
    {
        std::cout << "hydrostaticPressure: average of " << times.size() << " times (dry run)\n";
        return 0;
    }
    std::vector<ParticleSet> snapshots;
    for (const auto& t : times) snapshots.push_back(readParticles(caseDir, t.name, "fluid"));
    const ParticleSet walls = readParticles(caseDir, listTimeDirectories(caseDir).front().name, "boundary");
    const validation::HydrostaticResult r = validation::analyseHydrostatic(snapshots, walls, in);

    SummaryText s("hydrostaticPressure", times.back().name);
    s.put("H", r.H, "free surface above the bed: top particle + dx/2 (m)");
    s.put("rmsError", r.rmsError, "RMS of p - rho0 g (H - z) in the interior, fraction of rho0 g H");
    s.put("compared", double(r.compared), "interior particles (margin from walls, bed and surface)");
    s.put("margin", in.margin, "that margin (m)");
    s.put("outside", double(r.outside), "particle-snapshots outside the walls' bounding box");
    s.put("snapshots", r.snapshots, "time folders averaged, from " + times.front().name);
    io::writeFileAtomic(io::postProcessingFile(caseDir, "hydrostaticPressure", times.back().name, "summary"), s.str());
    std::cout << "hydrostaticPressure: times " << times.front().name << " to " << times.back().name << " ("
              << r.snapshots << "), H = " << r.H << " m, interior pressure RMS error " << 100 * r.rmsError
              << " % of rho0 g H over " << r.compared << " particles (margin " << in.margin << " m), " << r.outside
              << " outside the walls" << std::endl;
    return 0;
}
} // namespace sphFoam
