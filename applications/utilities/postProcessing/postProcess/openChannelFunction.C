// postProcess -func openChannel: depth, discharge, velocity and nu_t profiles,
// log-law fit and the measured Manning n, ks, Ce of a channel; writes
// postProcessing/openChannel/<time>/{summary.dat, profile.dat, sections.dat}.
#include "postProcessFunctions.H"

#include "OpenChannelAnalysis.H"

#include "error/error.H"
#include "postProcessing/TableFile.H"
#include "case/ParticleFields.H"
#include "case/SceneParameters.H"
#include "util/AtomicFile.H"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
using namespace sphFoam;

struct Reach
{
    double x0, x1;
    bool whole;   //!< the whole domain: nothing filtered
};

//- -reach 'x0 x1', else the default for the case (see postProcess -help).
Reach reachOf(const ArgList& args, const SceneParameters& s)
{
    if (args.found("reach"))
    {
        std::istringstream is(args.option("reach"));
        Reach r{0, 0, false};
        std::string rest;
        if (!(is >> r.x0 >> r.x1) || (is >> rest) || !(r.x1 > r.x0))
            throw FatalError("postProcess -reach '" + args.option("reach") + "': expected two positions 'x0 x1' (m) "
                             "with x0 < x1");
        return r;
    }
    if (s.hasInlet && s.hasOutlet)
    {
        const double L = s.outlet.x - s.inlet.x;
        return Reach{s.inlet.x + 0.25 * L, s.outlet.x - 0.1 * L, false};
    }
    return Reach{s.lower.x, s.upper.x, true};
}

//- The fluid particles within the reach (an inlet's buffer never counts).
ParticleSet inReach(const ParticleSet& f, const Reach& r)
{
    ParticleSet out(f.name);
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f.patch[i] == ParticleSet::fluidPatch && (r.whole || (f.x[i].x >= r.x0 && f.x[i].x < r.x1)))
            out.push_back(f.particle(i));
    return out;
}

OpenChannelInputs channelInputs(const SceneParameters& s)
{
    OpenChannelInputs in;
    in.dx = s.dx;
    in.g = std::sqrt(magSqr(s.g));
    if (!(s.g.z < 0)) throw FatalError("constant/g: the channel's bed must be the plane z = 0, gravity pointing down z");
    in.S0 = s.g.x / -s.g.z;   // tan(theta) of the tilted gravity
    if (!(in.S0 > 0))
        throw FatalError("constant/g: no bed slope (g_x = " + std::to_string(s.g.x)
                         + "): openChannel expects gravity tilted by the slope, flow along +x");
    in.alpha = s.alpha;
    in.length = s.upper.x - s.lower.x;
    if (s.dimension == 3)
    {
        in.width = s.upper.y - s.lower.y;
        in.rectangular = !s.periodic[1];
    }
    for (const auto& p : s.patches)
        if (p.friction) { in.Crough = p.Crough; break; }
    return in;
}

void writeOpenChannel(const std::filesystem::path& caseDir, const std::string& timeName, const OpenChannelResult& r)
{
    io::writeFileAtomic(io::postProcessingFile(caseDir, "openChannel", timeName, "summary"),
                        openChannelSummaryText(r, timeName));
    io::Table profile;
    profile.comments = {"openChannel profile: layers of dx above the bed",
                        "u: volume-weighted mean u_x; nut = g S0 (H - z)/(du/dz) (Eqs. 14, 20);",
                        "nutParabola: Eq. 21; uFit: log-law fit (Eq. 19); uLogLaw: Eq. 12 with the measured vstar, ks"};
    profile.columns = {"z", "u", "nut", "nutParabola", "uFit", "uLogLaw"};
    for (const auto& p : r.profile) profile.rows.push_back({p.z, p.u, p.nut, p.nutParabola, p.uFit, p.uLogLaw});
    io::writeTable(io::postProcessingFile(caseDir, "openChannel", timeName, "profile"), profile);
    io::Table sections;
    sections.comments = {"openChannel sections: slices along x"};
    sections.columns = {"x", "H", "q", "U", "rho", "momentum"};
    for (const auto& s : r.sections) sections.rows.push_back({s.x, s.H, s.q, s.U, s.rho, s.momentum});
    io::writeTable(io::postProcessingFile(caseDir, "openChannel", timeName, "sections"), sections);
}
} // namespace

namespace sphFoam
{
int postProcessFunctions::openChannel(const ArgList& args)
{
    const auto caseDir = args.caseDir();
    const SceneParameters scene = SceneParameters::read(caseDir);
    OpenChannelInputs in = channelInputs(scene);
    const Reach reach = reachOf(args, scene);
    if (!reach.whole) in.length = reach.x1 - reach.x0;

    const auto times = selectedTimes(args, caseDir);

    std::cout << "openChannel: S0 " << in.S0 << ", dx " << in.dx << ", alpha " << in.alpha << ", L "
              << in.length << " m";
    if (!reach.whole) std::cout << " (the reach x = " << reach.x0 << " to " << reach.x1 << " m)";
    std::cout << ", C_rough " << in.Crough << "\n\n"
              << std::setw(10) << "Time" << std::setw(10) << "H" << std::setw(10) << "q" << std::setw(10)
              << "V" << std::setw(10) << "n" << std::setw(10) << "a/v*" << std::setw(10) << "Ce"
              << std::setw(12) << "logLawRms" << std::endl;
    const auto report = [&](const std::string& name, const OpenChannelResult& r) {
        std::cout << std::setw(10) << name << std::setprecision(4) << std::setw(10) << r.H << std::setw(10)
                  << r.q << std::setw(10) << r.V << std::setw(10) << r.n << std::setw(10) << r.aOverVstar
                  << std::setw(10) << r.Ce << std::setw(12) << r.logLawRmsDeviation << std::endl;
    };
    if (args.found("average"))
    {
        // Volume-weighted means are linear in the particles: the snapshots
        // together, each particle's mass (so its volume) divided by K, give
        // the time averages of H, q, u(z) and the sections; the fit is then
        // made on the time-averaged profile.
        if (args.dryRun()) { std::cout << "average of " << times.size() << " times (dry run)\n"; return 0; }
        ParticleSet all("fluid");
        const real w = real(1) / real(times.size());
        for (const auto& t : times)
        {
            const ParticleSet f = inReach(readParticles(caseDir, t.name, "fluid"), reach);
            for (std::size_t i = 0; i < f.size(); ++i)
                all.push_back(f.x[i], f.U[i], f.rho[i], f.p[i], f.mass[i] * w, f.patch[i], f.id[i]);
        }
        OpenChannelResult r = analyseOpenChannel(all, in);
        r.averagedFrom = times.front().value;
        r.snapshots = int(times.size());
        writeOpenChannel(caseDir, times.back().name, r);
        report(times.front().name + "-" + times.back().name, r);
        return 0;
    }
    for (const auto& t : times)
    {
        if (args.dryRun()) { std::cout << std::setw(10) << t.name << "  (dry run)\n"; continue; }
        const ParticleSet fluid = inReach(readParticles(caseDir, t.name, "fluid"), reach);
        const OpenChannelResult r = analyseOpenChannel(fluid, in);
        writeOpenChannel(caseDir, t.name, r);
        report(t.name, r);
    }
    return 0;
}
} // namespace sphFoam
