// postProcess -func damBreakFront [-columnWidth a] [-reference FILE] [-range 'Tmin Tmax']: the surge
// front of a dam break (the largest x of the fluid, from the left wall) at
// every selected time, in Martin & Moyce's variables T = t sqrt(2g/a),
// Z = x/a, and its RMS against their measurements (SurgeFront.H). Writes
// postProcessing/damBreakFront/<first time>/{front.dat, summary.dat}.
#include "postProcessFunctions.H"

#include "SummaryText.H"
#include "SurgeFront.H"

#include "dictionary/Dictionary.H"
#include "error/error.H"
#include "postProcessing/TableFile.H"
#include "case/ParticleFields.H"
#include "case/SceneParameters.H"
#include "util/AtomicFile.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace sphFoam
{
int postProcessFunctions::damBreakFront(const ArgList& args)
{
    const auto caseDir = args.caseDir();
    const SceneParameters scene = SceneParameters::read(caseDir);
    const double g = std::sqrt(magSqr(scene.g));
    const auto times = selectedTimes(args, caseDir);
    const auto all = listTimeDirectories(caseDir);
    const std::filesystem::path refFile =
        args.found("reference") ? std::filesystem::path(args.option("reference")) : validation::defaultMartinMoyceFile();
    const auto reference = validation::readFrontCsv(refFile);
    double Tmin = 0.8, Tmax = 3.0;
    if (args.found("range"))
    {
        std::istringstream is(args.option("range"));
        std::string rest;
        if (!(is >> Tmin >> Tmax) || (is >> rest) || !(Tmin >= 0) || !(Tmax > Tmin))
            throw FatalError("postProcess -range '" + args.option("range") + "': expected two times 'Tmin Tmax' "
                             "(Martin & Moyce's T = t sqrt(2g/a)) with 0 <= Tmin < Tmax");
    }
    if (args.dryRun())
    {
        std::cout << "damBreakFront: " << times.size() << " times against " << refFile.string() << " (dry run)\n";
        return 0;
    }

    // The wall the column leans on: the walls' smallest x (the boundary is static).
    const ParticleSet walls = readParticles(caseDir, all.front().name, "boundary");
    if (walls.size() == 0) throw FatalError("damBreakFront: " + caseDir.string() + " has no wall particles");
    const double xWall = std::min_element(walls.x.begin(), walls.x.end(),
                                           [](const dvec& p, const dvec& q) { return p.x < q.x; })->x;
    const auto frontOf = [&](const ParticleSet& f) {
        double front = -1e300;
        for (const auto& x : f.x) front = std::max(front, x.x);
        return front - xWall;
    };
    double a = 0;
    if (args.found("columnWidth"))
    {
        a = std::stod(args.option("columnWidth"));
        if (!(a > 0)) throw FatalError("postProcess: -columnWidth must be a positive length (m), got " + args.option("columnWidth"));
    }
    else   // the initial column: its last particle layer's centre is dx/2 inside its face
        a = frontOf(readParticles(caseDir, all.front().name, "fluid")) + 0.5 * scene.dx;

    io::Table table;
    table.comments = {"damBreakFront: surge front from the wall at x = " + formatScalar(xWall, 8) + " m, column a = "
                      + formatScalar(a, 8) + " m", "T = t sqrt(2 g / a), Z = xFront / a (Martin & Moyce 1952)"};
    table.columns = {"Time", "xFront", "T", "Z"};
    std::vector<validation::FrontPoint> front;
    const double Tscale = std::sqrt(2 * g / a);
    for (const auto& t : times)
    {
        const double x = frontOf(readParticles(caseDir, t.name, "fluid"));
        front.push_back({t.value * Tscale, x / a});
        table.rows.push_back({t.value, x, front.back().T, front.back().Z});
    }
    const validation::FrontError e = validation::surgeFrontError(front, reference, Tmin, Tmax);

    const std::string at = times.front().name;
    io::writeTable(io::postProcessingFile(caseDir, "damBreakFront", at, "front"), table);
    SummaryText s("damBreakFront", at);
    s.put("a", a, "column width (m): initial front + dx/2 unless -columnWidth");
    s.put("rawRms", e.raw, "RMS of Z - Z_ref over the reference points at T " + formatScalar(Tmin, 4) + "-" + formatScalar(Tmax, 4));
    s.put("shiftedRms", e.shifted, "the same after the best time shift");
    s.put("shift", e.shift, "that shift dT (simulated T + dT against reference T)");
    s.put("points", e.points, "reference points compared");
    s.put("Tmin", Tmin, "compared from this T");
    s.put("Tmax", Tmax, "to this T");
    io::writeFileAtomic(io::postProcessingFile(caseDir, "damBreakFront", at, "summary"), s.str());

    std::cout << "damBreakFront: wall at x = " << xWall << " m, column a = " << a << " m, reference " << refFile.string()
              << "\n\n" << std::setw(10) << "T" << std::setw(10) << "Z" << "\n";
    for (const auto& p : front) std::cout << std::setprecision(4) << std::setw(10) << p.T << std::setw(10) << p.Z << "\n";
    std::cout << "\nfront RMS against the reference (" << e.points << " points, T " << Tmin << "-" << Tmax << "): raw " << e.raw << ", shifted "
              << e.shifted << " at dT = " << e.shift << std::endl;
    return 0;
}
} // namespace sphFoam
