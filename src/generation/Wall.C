#include "Wall.H"

#include "dictionary/Dictionary.H"

#include <cmath>

namespace sphFoam
{
Wall Wall::read(const std::string& name, const Dictionary& d, int dimension)
{
    Wall w;
    w.name = name;
    w.dict = &d;
    w.patch = d.getOrDefault<std::string>("patch", name);
    // A wall of the other dimension's kind says so (a 2-D case turned 3-D
    // keeps its lines, and the bare list of valid names did not say why).
    const std::string wrongKind = dimension == 2 ? "rectangle" : "line";
    if (d.found("type") && d.get<std::string>("type") == wrongKind)
        d.fatal("type", std::string("is '") + wrongKind + "', a wall of " + (dimension == 2 ? "3-D" : "2-D")
                            + " cases; with dimension " + std::to_string(dimension) + " a wall is "
                            + (dimension == 2 ? "a line: points ((x 0 z) (x 0 z) ...)"
                                              : "a rectangle: origin (x y z); edge1 (dx dy dz); edge2 (dx dy dz)"));
    w.type = d.getWord("type", dimension == 2 ? std::vector<std::string>{"line"} : std::vector<std::string>{"rectangle"});
    if (w.type == "line")
    {
        w.points = d.get<std::vector<dvec>>("points");
        if (w.points.size() < 2) d.fatalExpects("points", "at least two points ((x 0 z) (x 0 z) ...)");
        for (auto& p : w.points) p.y = 0;
        w.keyword = "points";
    }
    else
    {
        w.origin = d.get<dvec>("origin");
        w.edge1 = d.get<dvec>("edge1");
        w.edge2 = d.get<dvec>("edge2");
        if (magSqr(w.edge1) <= 0) d.fatalExpects("edge1", "a non-zero edge vector");
        if (magSqr(w.edge2) <= 0) d.fatalExpects("edge2", "a non-zero edge vector");
        w.keyword = "origin";
    }
    return w;
}

std::vector<dvec> Wall::generate(double dxc) const
{
    std::vector<dvec> x;
    auto divisions = [&](double length) { return std::max(1L, long(std::llround(length / dxc))); };
    if (type == "line")
    {
        x.push_back(points[0]);
        for (std::size_t s = 1; s < points.size(); ++s)
        {
            const dvec a = points[s - 1], d = points[s] - a;
            const long n = divisions(std::sqrt(magSqr(d)));
            for (long i = 1; i <= n; ++i) x.push_back(a + d * (double(i) / double(n)));
        }
    }
    else
    {
        const long n1 = divisions(std::sqrt(magSqr(edge1))), n2 = divisions(std::sqrt(magSqr(edge2)));
        for (long j = 0; j <= n2; ++j)
            for (long i = 0; i <= n1; ++i)
                x.push_back(origin + edge1 * (double(i) / double(n1)) + edge2 * (double(j) / double(n2)));
    }
    return x;
}
} // namespace sphFoam
