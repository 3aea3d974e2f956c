#include "BlockLayout.H"

#include <algorithm>
#include <cmath>
#include <map>

namespace sphFoam
{
namespace
{
const char* axisName = "xyz";
std::string axis(int a) { return std::string(1, axisName[a]); }
} // namespace

std::string BlockLayout::box(int a) const
{
    return "the domain box spans " + axis(a) + " " + formatScalar(scene.lower[a]) + " .. " + formatScalar(scene.upper[a]);
}

// The domain box holds every particle along its non-periodic axes (sphFoam's
// guard stops a run with particles outside it): refuse, before anything is
// filled or written, a box turned inside out, a wall or a fluid block that
// leaves it, and a block longer than its period.
void checkInsideDomain(const BlockLayout& L)
{
    const SceneParameters& s = L.scene;
    const dvec &lo = s.lower, &hi = s.upper;
    const Dictionary* domainDict = L.dict.findDict("domain");
    for (int a = 0; a < 3; ++a)
        if (L.active(a) && !(hi[a] > lo[a]))
            (domainDict ? *domainDict : L.dict).fatal(domainDict ? "upper" : "walls",
                "the domain's upper bound must exceed its lower bound along " + axis(a) + " (" + L.box(a) + ")");
    const double tol = L.tol;
    for (std::size_t w = 0; w < L.walls.size(); ++w)
        for (const auto& p : L.wallPoints[w])
            for (int a = 0; a < 3; ++a)
            {
                if (!L.active(a) || s.periodic[a] || (p[a] >= lo[a] - tol && p[a] <= hi[a] + tol)) continue;
                const Wall& wall = L.walls[w];
                wall.dict->fatal(wall.keyword,
                    "puts wall '" + wall.name + "' outside the domain box: it reaches " + axis(a) + " = "
                    + formatScalar(p[a]) + " but " + L.box(a) + " (extend the domain's "
                    + (p[a] < lo[a] ? "lower" : "upper") + " bound, or shorten the wall)");
            }
    for (const auto& b : L.blocks)
        for (int a = 0; a < 3; ++a)
        {
            if (!L.active(a)) continue;
            if (s.periodic[a])
            {
                if (b.max[a] - b.min[a] > hi[a] - lo[a] + tol)
                    b.dict->fatal(b.maxKeyword, "fluid block '" + b.name + "' is longer along " + axis(a) + " ("
                                  + formatScalar(b.max[a] - b.min[a]) + " m) than the period ("
                                  + formatScalar(hi[a] - lo[a]) + " m): its particles would overlap their images");
                continue;
            }
            if (b.min[a] < lo[a] - tol || b.max[a] > hi[a] + tol)
            {
                const bool above = b.max[a] > hi[a] + tol;
                b.dict->fatal(above ? b.maxKeyword : b.minKeyword,
                    "puts fluid block '" + b.name + "' outside the domain box: the block spans " + axis(a) + " "
                    + formatScalar(b.min[a]) + " .. " + formatScalar(b.max[a]) + " but " + L.box(a) + " ("
                    + (above ? "raise the domain's upper" : "lower the domain's lower") + " bound"
                    + (above && a == 2 ? ", with head room above the free surface" : "") + ")");
            }
        }
}

void checkFluidWithinWalls(const BlockLayout& L)
{
    const SceneParameters& s = L.scene;
    for (const auto& b : L.blocks)
        for (int a = 0; a < 3; ++a)
        {
            if (s.periodic[a] || !L.active(a) || L.wallUpper[a] - L.wallLower[a] < s.dx) continue;
            if (b.min[a] < L.wallLower[a] - 1e-9 || b.max[a] > L.wallUpper[a] + 1e-9)
                b.dict->fatal(b.minKeyword, "puts fluid block '" + b.name + "' outside every wall along " + axis(a)
                              + " (walls span " + formatScalar(L.wallLower[a]) + " .. " + formatScalar(L.wallUpper[a])
                              + ")");
        }
}

namespace
{
//- Columns (dx wide) across gravity, wrapped along periodic axes.
struct Columns
{
    const SceneParameters& s;
    std::vector<int> across;   //!< the axes across gravity

    long index(const dvec& x, int a) const { return long(std::floor((x[a] - s.lower[a]) / s.dx)); }
    long wrap(long c, int a) const
    {
        if (!s.periodic[a]) return c;
        const long n = std::max(1L, std::lround((s.upper[a] - s.lower[a]) / s.dx));
        return ((c % n) + n) % n;
    }
    std::pair<long, long> key(long c0, long c1) const
    {
        return {wrap(c0, across[0]), across.size() > 1 ? wrap(c1, across[1]) : 0};
    }
    std::pair<long, long> key(const dvec& x) const
    {
        return key(index(x, across[0]), across.size() > 1 ? index(x, across[1]) : 0);
    }
};

//- The block a fluid particle came from (for the message).
const FluidBlock& blockOf(const BlockLayout& L, const dvec& x)
{
    for (const auto& b : L.blocks)
    {
        bool inside = true;
        for (int a = 0; a < 3; ++a)
            if (L.active(a) && !L.scene.periodic[a] && (x[a] < b.min[a] - L.tol || x[a] > b.max[a] + L.tol))
                inside = false;
        if (inside) return b;
    }
    return L.blocks.front();
}
} // namespace

// A wall that stops short of the fluid (a bed shorter than the period, a tank
// floor narrower than its water) or lies above it lets the fluid fall out of
// the domain.
void checkWallBelowFluid(const BlockLayout& L, const CellGrid& grid, const ParticleSet& fluid)
{
    const SceneParameters& s = L.scene;
    int down = -1;
    for (int a = 0; a < 3; ++a)
        if (L.active(a) && std::abs(s.g[a]) > 0 && (down < 0 || std::abs(s.g[a]) > std::abs(s.g[down]))) down = a;
    if (down < 0 || fluid.empty()) return;
    const double up = s.g[down] < 0 ? 1.0 : -1.0;   // height = up * x[down]
    Columns columns{s, {}};
    for (int a = 0; a < 3; ++a)
        if (L.active(a) && a != down) columns.across.push_back(a);
    const std::vector<int>& across = columns.across;

    // The lowest wall particle in each column.
    std::map<std::pair<long, long>, double> lowestWall;
    for (const auto& points : L.wallPoints)
        for (dvec p : points)
        {
            grid.wrap(p);
            const auto key = columns.key(p);
            const auto it = lowestWall.find(key);
            if (it == lowestWall.end() || up * p[down] < it->second) lowestWall[key] = up * p[down];
        }
    const long reach1 = across.size() > 1 ? 1 : 0;
    for (const dvec& x : fluid.x)
    {
        const long c0 = columns.index(x, across[0]), c1 = across.size() > 1 ? columns.index(x, across[1]) : 0;
        bool bounded = false;
        for (long d0 = -1; d0 <= 1 && !bounded; ++d0)
            for (long d1 = -reach1; d1 <= reach1 && !bounded; ++d1)
            {
                const auto it = lowestWall.find(columns.key(c0 + d0, c1 + d1));
                if (it != lowestWall.end() && it->second <= up * x[down] + 1e-9) bounded = true;
            }
        if (bounded) continue;
        std::string where;
        for (int a : across) where += std::string(where.empty() ? "" : ", ") + axisName[a] + " = " + formatScalar(x[a]);
        const FluidBlock& from = blockOf(L, x);
        from.dict->fatal(from.minKeyword, "fluid block '" + from.name + "' has no wall below it (along gravity, " + axis(down)
                         + ") at " + where
                         + ": no wall bounds the fluid there, it would fall out of the domain (extend a wall "
                           "under the whole block" + (s.periodic[across[0]] ? ", the bed over the whole period" : "")
                         + ")");
    }
}
} // namespace sphFoam
