#include "BlockParticles.H"

#include "case/InletBuffer.H"

#include "FluidBlock.H"
#include "Wall.H"

#include "CellGrid.H"
#include "CellList.H"
#include "dictionary/Dictionary.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace sphFoam
{
namespace
{
const auto positive = [](double v) { return v > 0; };

//- Canonical position of a wall particle: wrapped along periodic axes, the
//  upper face of a period mapped onto its lower face.
dvec canonical(dvec p, const CellGrid& grid, double tol)
{
    grid.wrap(p);
    for (int a = 0; a < 3; ++a)
        if (grid.periodic(a) && std::abs(p[a] - grid.upper()[a]) < tol) p[a] = grid.lower()[a];
    return p;
}
}

std::string GeneratedCase::domainDictText() const
{
    std::ostringstream os;
    os.precision(12);
    os << foamFileHeader("dictionary", "domain", "constant").toString()
       << "// Written by blockParticles: read by sphFoam for the cell grid and periodicity.\n\n"
       << "dimension       " << scene.dimension << ";\n"
       << "dx              " << scene.dx << ";\n"
       << "dxc             " << scene.dxc << ";\n"
       << "lower           (" << scene.lower.x << " " << scene.lower.y << " " << scene.lower.z << ");\n"
       << "upper           (" << scene.upper.x << " " << scene.upper.y << " " << scene.upper.z << ");\n"
       << "periodic        (";
    const char* axes[] = {"x", "y", "z"};
    bool first = true;
    for (int a = 0; a < 3; ++a)
        if (scene.periodic[a]) { os << (first ? "" : " ") << axes[a]; first = false; }
    os << ");\npatches         (";
    for (std::size_t i = 0; i < patches.size(); ++i) os << (i ? " " : "") << patches[i];
    os << ");\n";
    return os.str();
}

namespace
{
//- An inlet in constant/boundaryProperties: its buffer belongs to the start
//  (a parallel run could not make it), so blockParticles makes it.
void addInletBufferIfAny(const std::filesystem::path& caseDir, GeneratedCase& out)
{
    const auto file = caseDir / "constant" / "boundaryProperties";
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return;
    const Dictionary b = Dictionary::read(file);
    bool inlet = false;
    for (const auto& key : b.toc())
        if (b.isDict(key) && b.subDict(key).found("type") && b.subDict(key).get<std::string>("type") == "inlet")
            inlet = true;
    if (!inlet) return;
    // The interaction radius (the buffer's length) needs the kernel and the patches' r0.
    SceneParameters& s = out.scene;
    const auto schemes = caseDir / "system" / "sphSchemes";
    if (std::filesystem::exists(schemes, ec)) s.readSchemes(Dictionary::read(schemes));
    s.readBoundaries(b, out.patches);
    out.inletBuffer = addInletBuffer(s, out.fluid);
}
} // namespace

GeneratedCase generateBlockParticles(const std::filesystem::path& caseDir)
{
    const auto dictPath = caseDir / "system" / "blockParticlesDict";
    std::error_code ec;
    if (!std::filesystem::exists(dictPath, ec)) throw FatalError("cannot find " + dictPath.string());
    const Dictionary dict = Dictionary::read(dictPath);

    GeneratedCase out;
    SceneParameters& s = out.scene;
    s.readTransport(caseDir);
    s.dimension = dict.getCheck<int>("dimension", [](int v) { return v == 2 || v == 3; }, "2 or 3");
    s.dx = dict.getCheck<double>("dx", positive, "a positive scalar (fluid particle spacing, m)");
    s.dxc = dict.getCheck<double>("dxc", positive, "a positive scalar (boundary particle spacing, m)");
    if (s.dxc > s.dx)
        dict.fatal("dxc", "must not exceed dx (" + formatScalar(s.dx) + "): the wall would leak; the paper uses dxc = 0.4 dx");
    const double wallGap = dict.found("wallGap")
        ? dict.getCheck<double>("wallGap", [](double v) { return v >= 0; }, "a non-negative distance (m)") : 0.5 * s.dx;

    // Walls
    const Dictionary& wallsDict = dict.subDict("walls");
    std::vector<Wall> walls;
    for (const auto& e : wallsDict.entries())
    {
        if (!e.isDict()) wallsDict.fatalExpects(e.keyword(), "a wall sub-dictionary { type line; points (...); }");
        walls.push_back(Wall::read(e.keyword(), e.dict(), s.dimension));
        if (std::find(out.patches.begin(), out.patches.end(), walls.back().patch) == out.patches.end())
            out.patches.push_back(walls.back().patch);
    }
    if (walls.empty()) dict.fatal("walls", "needs at least one wall");

    // Fluid blocks
    const Dictionary& fluidDict = dict.subDict("fluid");
    std::vector<FluidBlock> blocks;
    for (const auto& e : fluidDict.entries())
    {
        if (!e.isDict()) fluidDict.fatalExpects(e.keyword(), "a fluid block sub-dictionary { type box; min (..); max (..); }");
        blocks.push_back(FluidBlock::read(e.keyword(), e.dict(), s.dimension));
        for (std::size_t b = 0; b + 1 < blocks.size(); ++b)
            if (blocks.back().overlaps(blocks[b], s.dimension))
                fluidDict.fatal(e.keyword(), "overlaps fluid block '" + blocks[b].name + "'");
    }
    if (blocks.empty()) dict.fatal("fluid", "needs at least one fluid block");

    // Wall particles and their extent
    std::vector<dvec> wx;
    std::vector<int> wpatch;
    dvec wlo(1e300, 1e300, 1e300), whi(-1e300, -1e300, -1e300);
    std::vector<std::vector<dvec>> wallPoints;
    for (const auto& w : walls)
    {
        wallPoints.push_back(w.generate(s.dxc));
        for (const auto& p : wallPoints.back())
            for (int a = 0; a < 3; ++a) { wlo[a] = std::min(wlo[a], p[a]); whi[a] = std::max(whi[a], p[a]); }
    }

    // Domain: given, or the extent of walls and fluid with a margin of a few dx.
    dvec lo = wlo, hi = whi;
    for (const auto& b : blocks)
        for (int a = 0; a < 3; ++a) { lo[a] = std::min(lo[a], b.min[a]); hi[a] = std::max(hi[a], b.max[a]); }
    const double margin = 3 * s.dx;
    for (int a = 0; a < 3; ++a) { lo[a] -= margin; hi[a] += margin; }
    if (s.dimension == 2) lo.y = hi.y = 0;
    if (const Dictionary* dd = dict.findDict("domain"))
    {
        lo = dd->getOrDefault<dvec>("lower", lo);
        hi = dd->getOrDefault<dvec>("upper", hi);
        for (const auto& a : dd->getOrDefault<std::vector<std::string>>("periodic", {}))
        {
            const int axis = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
            if (axis < 0 || (s.dimension == 2 && axis == 1)) dd->fatalExpects("periodic", "a list of axes among x, z (2-D) or x, y, z");
            if (!dd->found("lower") || !dd->found("upper"))
                dd->fatal("periodic", "needs 'lower' and 'upper': they set the period");
            s.periodic[axis] = true;
            const double period = hi[axis] - lo[axis];
            if (std::abs(period / s.dx - std::round(period / s.dx)) > 1e-6)
                dd->fatal("upper", "the period along " + a + " (" + formatScalar(period)
                          + " m) must be a whole number of dx (" + formatScalar(s.dx) + ")");
        }
    }
    s.lower = lo;
    s.upper = hi;

    // The domain box holds every particle along its non-periodic axes (sphFoam's
    // guard stops a run with particles outside it): refuse, before anything is
    // filled or written, a box turned inside out, a wall or a fluid block that
    // leaves it, and a block longer than its period.
    const char* axisName = "xyz";
    const auto active = [&](int a) { return !(s.dimension == 2 && a == 1); };
    const auto box = [&](int a) {
        return "the domain box spans " + std::string(1, axisName[a]) + " " + formatScalar(lo[a]) + " .. " + formatScalar(hi[a]);
    };
    const Dictionary* domainDict = dict.findDict("domain");
    for (int a = 0; a < 3; ++a)
        if (active(a) && !(hi[a] > lo[a]))
            (domainDict ? *domainDict : dict).fatal(domainDict ? "upper" : "walls",
                "the domain's upper bound must exceed its lower bound along " + std::string(1, axisName[a]) + " ("
                + box(a) + ")");
    const double tol = 1e-9 * std::max(1.0, std::abs(hi.x - lo.x) + std::abs(hi.z - lo.z));
    for (std::size_t w = 0; w < walls.size(); ++w)
        for (const auto& p : wallPoints[w])
            for (int a = 0; a < 3; ++a)
            {
                if (!active(a) || s.periodic[a] || (p[a] >= lo[a] - tol && p[a] <= hi[a] + tol)) continue;
                walls[w].dict->fatal(walls[w].type == "line" ? "points" : "origin",
                    "puts wall '" + walls[w].name + "' outside the domain box: it reaches " + std::string(1, axisName[a])
                    + " = " + formatScalar(p[a]) + " but " + box(a) + " (extend the domain's "
                    + (p[a] < lo[a] ? "lower" : "upper") + " bound, or shorten the wall)");
            }
    for (const auto& b : blocks)
        for (int a = 0; a < 3; ++a)
        {
            if (!active(a)) continue;
            if (s.periodic[a])
            {
                if (b.max[a] - b.min[a] > hi[a] - lo[a] + tol)
                    b.dict->fatal("max", "fluid block '" + b.name + "' is longer along " + std::string(1, axisName[a])
                                  + " (" + formatScalar(b.max[a] - b.min[a]) + " m) than the period ("
                                  + formatScalar(hi[a] - lo[a]) + " m): its particles would overlap their images");
                continue;
            }
            if (b.min[a] < lo[a] - tol || b.max[a] > hi[a] + tol)
            {
                const bool above = b.max[a] > hi[a] + tol;
                b.dict->fatal(above ? "max" : "min",
                    "puts fluid block '" + b.name + "' outside the domain box: the block spans "
                    + std::string(1, axisName[a]) + " " + formatScalar(b.min[a]) + " .. " + formatScalar(b.max[a])
                    + " but " + box(a) + " (" + (above ? "raise the domain's upper" : "lower the domain's lower")
                    + " bound" + (above && a == 2 ? ", with head room above the free surface" : "") + ")");
            }
        }

    const CellGrid grid(lo, hi, std::max(s.dx, wallGap) * 1.0001, s.dimension, s.periodic);

    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        const int patch = int(std::find(out.patches.begin(), out.patches.end(), walls[w].patch) - out.patches.begin());
        for (const auto& p : wallPoints[w]) { wx.push_back(p); wpatch.push_back(patch); }
    }
    // One particle where walls meet (shared corners) or a wall meets its periodic
    // image; the first wall's patch keeps it.
    {
        const double tol = 1e-3 * s.dxc;
        std::set<std::tuple<long, long, long>> seen;
        std::vector<dvec> kept;
        std::vector<int> keptPatch;
        for (std::size_t i = 0; i < wx.size(); ++i)
        {
            const dvec p = canonical(wx[i], grid, tol);
            if (seen.insert(std::make_tuple(std::lround(p.x / tol), std::lround(p.y / tol), std::lround(p.z / tol))).second)
            {
                kept.push_back(p);
                keptPatch.push_back(wpatch[i]);
            }
        }
        wx.swap(kept);
        wpatch.swap(keptPatch);
    }
    for (std::size_t i = 0; i < wx.size(); ++i)
    {
        Particle q;
        q.x = wx[i];
        q.patch = wpatch[i];
        q.id = std::int64_t(i);
        out.boundary.push_back(q);
    }

    // Fluid must lie inside the walls' extent along the axes they span.
    for (const auto& b : blocks)
        for (int a = 0; a < 3; ++a)
        {
            if (s.periodic[a] || (s.dimension == 2 && a == 1) || whi[a] - wlo[a] < s.dx) continue;
            if (b.min[a] < wlo[a] - 1e-9 || b.max[a] > whi[a] + 1e-9)
                b.dict->fatal("min", "puts fluid block '" + b.name + "' outside every wall along "
                              + std::string(1, "xyz"[a]) + " (walls span " + formatScalar(wlo[a]) + " .. "
                              + formatScalar(whi[a]) + ")");
        }

    // Fill the blocks, dropping particles too close to a wall.
    CellList wallCells;
    wallCells.build(out.boundary.x, grid);
    for (const auto& b : blocks)
    {
        ParticleSet block("fluid");
        b.fill(block, s);
        const std::size_t before = out.fluid.size();
        for (std::size_t i = 0; i < block.size(); ++i)
        {
            dvec xi = block.x[i];
            grid.wrap(xi);
            block.x[i] = xi;
            bool nearWall = false;
            wallCells.forEachNeighbour(xi, [&](int j, const dvec& shift) {
                if (magSqr(xi - (out.boundary.x[j] + shift)) < wallGap * wallGap) nearWall = true;
            });
            if (nearWall) { ++out.droppedNearWalls; continue; }
            Particle q = block.particle(i);
            q.id = std::int64_t(out.fluid.size());
            out.fluid.push_back(q);
        }
        if (out.fluid.size() == before)
            b.dict->fatal("max", "fluid block '" + b.name + "' holds no particle (smaller than dx = "
                          + formatScalar(s.dx) + " or entirely within wallGap of a wall)");
    }

    // Every fluid column has a wall below it (along gravity): a wall that stops
    // short of the fluid (a bed shorter than the period, a tank floor narrower
    // than its water) or lies above it lets the fluid fall out of the domain.
    int down = -1;
    for (int a = 0; a < 3; ++a)
        if (active(a) && std::abs(s.g[a]) > 0 && (down < 0 || std::abs(s.g[a]) > std::abs(s.g[down]))) down = a;
    if (down >= 0 && !out.fluid.empty())
    {
        const double up = s.g[down] < 0 ? 1.0 : -1.0;   // height = up * x[down]
        std::vector<int> across;
        for (int a = 0; a < 3; ++a)
            if (active(a) && a != down) across.push_back(a);
        const auto column = [&](const dvec& x, int a) { return long(std::floor((x[a] - lo[a]) / s.dx)); };
        const auto wrapColumn = [&](long c, int a) {
            if (!s.periodic[a]) return c;
            const long n = std::max(1L, std::lround((hi[a] - lo[a]) / s.dx));
            return ((c % n) + n) % n;
        };
        // The lowest wall particle in each column (dx wide) across gravity.
        std::map<std::pair<long, long>, double> lowestWall;
        for (std::size_t w = 0; w < walls.size(); ++w)
        {
            for (const auto& p0 : wallPoints[w])
            {
                dvec p = p0;
                grid.wrap(p);
                const std::pair<long, long> key(wrapColumn(column(p, across[0]), across[0]),
                                                across.size() > 1 ? wrapColumn(column(p, across[1]), across[1]) : 0);
                const auto it = lowestWall.find(key);
                if (it == lowestWall.end() || up * p[down] < it->second) lowestWall[key] = up * p[down];
            }
        }
        for (std::size_t i = 0; i < out.fluid.size(); ++i)
        {
            const dvec& x = out.fluid.x[i];
            const long c0 = column(x, across[0]), c1 = across.size() > 1 ? column(x, across[1]) : 0;
            bool bounded = false;
            for (long d0 = -1; d0 <= 1 && !bounded; ++d0)
                for (long d1 = (across.size() > 1 ? -1 : 0); d1 <= (across.size() > 1 ? 1 : 0) && !bounded; ++d1)
                {
                    const std::pair<long, long> key(wrapColumn(c0 + d0, across[0]),
                                                    across.size() > 1 ? wrapColumn(c1 + d1, across[1]) : 0);
                    const auto it = lowestWall.find(key);
                    if (it != lowestWall.end() && it->second <= up * x[down] + 1e-9) bounded = true;
                }
            if (bounded) continue;
            // The block the particle came from (ids run block by block).
            std::string where;
            for (int a : across) where += std::string(where.empty() ? "" : ", ") + axisName[a] + " = " + formatScalar(x[a]);
            const FluidBlock* from = &blocks.front();
            for (const auto& b : blocks)
            {
                bool inside = true;
                for (int a = 0; a < 3; ++a)
                    if (active(a) && !s.periodic[a] && (x[a] < b.min[a] - tol || x[a] > b.max[a] + tol)) inside = false;
                if (inside) { from = &b; break; }
            }
            from->dict->fatal("min", "fluid block '" + from->name + "' has no wall below it (along gravity, "
                              + std::string(1, axisName[down]) + ") at " + where
                              + ": no wall bounds the fluid there, it would fall out of the domain (extend a wall "
                              "under the whole block" + (s.periodic[across[0]] ? ", the bed over the whole period" : "")
                              + ")");
        }
    }
    addInletBufferIfAny(caseDir, out);
    return out;
}
} // namespace sphFoam
