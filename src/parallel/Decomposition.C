#include "Decomposition.H"

#include "ParticleSet.H"
#include "dictionary/Dictionary.H"
#include "case/SceneParameters.H"
#include "util/NumberFormat.H"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <system_error>

namespace sphFoam
{
namespace
{
const char* const axisNames[3] = {"x", "y", "z"};

std::string listText(const std::vector<int>& v)
{
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + std::to_string(v[i]);
    return s + ")";
}

//- The method's coefficients sub-dictionary (required: OpenFOAM's decomposePar
//  also reads <method>Coeffs, and a missing one is a misspelt one).
const Dictionary& coeffs(const Dictionary& d, const std::string& keyword, const std::string& example)
{
    if (!d.found(keyword)) d.fatal(keyword, "is required by method " + d.get<std::string>("method") + ": " + example);
    if (!d.isDict(keyword)) d.fatalExpects(keyword, "a sub-dictionary " + example);
    return d.subDict(keyword);
}

std::vector<double> equalCuts(double lo, double hi, int n)
{
    std::vector<double> c(n + 1);
    for (int i = 0; i <= n; ++i) c[i] = lo + (hi - lo) * double(i) / n;
    c[n] = hi;   // exactly the bound, whatever the round-off of the sum
    return c;
}

//- n intervals of [lo, hi] holding equal numbers of the coordinates v. A cut lies
//  half-way between two neighbouring distinct coordinates, never on a particle:
//  on a lattice whole columns share a coordinate, and a cut through a column
//  would leave its owner to round-off. Each cut is the distinct gap nearest the
//  ideal rank k N / n; with fewer distinct gaps than cuts the last subdomains
//  stay empty (decomposePar reports them).
std::vector<double> balancedCuts(std::vector<double> v, double lo, double hi, int n)
{
    std::sort(v.begin(), v.end());
    const std::size_t N = v.size();
    auto gap = [&](std::size_t j) { return j >= 1 && j < N && v[j - 1] < v[j]; };
    std::vector<double> c{lo};
    std::size_t previous = 0;
    for (int k = 1; k < n; ++k)
    {
        const std::size_t ideal = std::size_t(std::llround(double(k) * double(N) / n));
        std::size_t chosen = N;
        for (std::size_t d = 0; d < N && chosen == N; ++d)
        {
            if (ideal >= d && ideal - d > previous && gap(ideal - d)) chosen = ideal - d;
            else if (ideal + d > previous && gap(ideal + d)) chosen = ideal + d;
        }
        const double cut = chosen < N ? 0.5 * (v[chosen - 1] + v[chosen]) : hi;
        c.push_back(std::clamp(cut, c.back(), std::max(hi, c.back())));
        if (chosen < N) previous = chosen;
    }
    c.push_back(std::max(hi, c.back()));
    return c;
}

int product(const std::array<int, 3>& n) { return n[0] * n[1] * n[2]; }
} // namespace

std::string processorDirName(int p)
{
    return "processor" + std::to_string(p);
}

int Decomposition::owner(const dvec& x) const
{
    int i[3];
    for (int a = 0; a < 3; ++a)
    {
        // Interior cuts at or below x: a particle on a cut belongs to the box above it.
        const auto& c = cuts[a];
        i[a] = c.size() < 3 ? 0 : int(std::upper_bound(c.begin() + 1, c.end() - 1, x[a]) - (c.begin() + 1));
    }
    return i[0] + n[0] * (i[1] + n[1] * i[2]);
}

int Decomposition::cutAxis() const
{
    int axis = -1;
    for (int a = 0; a < 3; ++a)
        if (n[a] > 1)
        {
            if (axis >= 0) return -1;
            axis = a;
        }
    return axis;
}

void Decomposition::balanceAlong(std::vector<double> coordinates)
{
    const int a = cutAxis();
    if (a < 0 || coordinates.empty()) return;
    cuts[a] = balancedCuts(std::move(coordinates), cuts[a].front(), cuts[a].back(), n[a]);
}

void Decomposition::box(int p, dvec& lo, dvec& hi) const
{
    if (p < 0 || p >= product(n))
        throw FatalError("processor " + std::to_string(p) + " is not one of the " + std::to_string(product(n))
                         + " subdomains");
    const int i[3] = {p % n[0], (p / n[0]) % n[1], p / (n[0] * n[1])};
    for (int a = 0; a < 3; ++a)
    {
        if (int(cuts[a].size()) != n[a] + 1)
            throw FatalError(std::string("decomposition: ") + axisNames[a] + "Cuts has " + std::to_string(cuts[a].size())
                             + " positions for " + std::to_string(n[a]) + " subdomains");
        lo[a] = cuts[a][i[a]];
        hi[a] = cuts[a][i[a] + 1];
    }
}

Decomposition Decomposition::fromDict(const Dictionary& d, const SceneParameters& scene, const ParticleSet& fluid)
{
    Decomposition dec;
    dec.numberOfSubdomains =
        d.getCheck<int>("numberOfSubdomains", [](int v) { return v >= 1; }, "a positive number of subdomains");
    const std::string method = d.getWord("method", {"simple", "balanced"});
    for (int a = 0; a < 3; ++a) dec.cuts[a] = {scene.lower[a], scene.upper[a]};

    if (method == "simple")
    {
        const Dictionary& c = coeffs(d, "simpleCoeffs", "{ n (2 1 1); }");
        const std::vector<int> n = c.get<std::vector<int>>("n");
        if (n.size() != 3 || *std::min_element(n.begin(), n.end()) < 1)
            c.fatalExpects("n", "three positive numbers of subdomains (nx ny nz)");
        dec.n = {n[0], n[1], n[2]};
        if (scene.dimension == 2 && n[1] != 1)
            c.fatal("n", listText(n) + ": a 2-D case lies in the x-z plane, one cell thick in y: ny must be 1");
        if (product(dec.n) != dec.numberOfSubdomains)
            c.fatal("n", listText(n) + " makes " + std::to_string(product(dec.n))
                             + " subdomains but numberOfSubdomains is " + std::to_string(dec.numberOfSubdomains)
                             + ": nx ny nz must equal numberOfSubdomains");
        for (int a = 0; a < 3; ++a)
        {
            if (dec.n[a] > 1 && !(scene.upper[a] > scene.lower[a]))
                c.fatal("n", std::string("cannot cut along ") + axisNames[a] + ": the domain has no extent there");
            dec.cuts[a] = equalCuts(scene.lower[a], scene.upper[a], dec.n[a]);
        }
    }
    else
    {
        const Dictionary& c = coeffs(d, "balancedCoeffs", "{ axis x; }");
        const std::string axis = c.getWord("axis", {"x", "y", "z"});
        const int a = axis == "x" ? 0 : axis == "y" ? 1 : 2;
        if (scene.dimension == 2 && a == 1)
            c.fatal("axis", "y: a 2-D case lies in the x-z plane, one cell thick in y: valid axes are x and z");
        if (fluid.empty())
            c.fatal("axis", "method balanced cuts at equal fluid particle counts, but the case has no fluid particles");
        std::vector<double> v(fluid.size());
        for (std::size_t i = 0; i < fluid.size(); ++i) v[i] = fluid.x[i][a];
        dec.n[a] = dec.numberOfSubdomains;
        dec.cuts[a] = balancedCuts(std::move(v), scene.lower[a], scene.upper[a], dec.n[a]);
        dec.rebalance = c.found("rebalance")
            ? c.getCheck<double>("rebalance", [](double f) { return f >= 0 && f < 1e300; },
                                 "a fraction >= 0 (the largest rank's excess over the mean fluid count that "
                                 "moves the cuts; 0: never)")
            : 0.1;
    }
    return dec;
}

Decomposition Decomposition::read(const std::filesystem::path& file)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw FatalError("cannot find " + file.string() + " (decomposePar writes it)");
    const Dictionary d = Dictionary::read(file);
    Decomposition dec;
    dec.numberOfSubdomains =
        d.getCheck<int>("numberOfSubdomains", [](int v) { return v >= 1; }, "a positive number of subdomains");
    const std::vector<int> n = d.get<std::vector<int>>("n");
    if (n.size() != 3 || *std::min_element(n.begin(), n.end()) < 1)
        d.fatalExpects("n", "three positive numbers of subdomains (nx ny nz)");
    dec.n = {n[0], n[1], n[2]};
    if (product(dec.n) != dec.numberOfSubdomains)
        d.fatal("n", listText(n) + " makes " + std::to_string(product(dec.n)) + " subdomains but numberOfSubdomains is "
                         + std::to_string(dec.numberOfSubdomains));
    for (int a = 0; a < 3; ++a)
    {
        const std::string key = std::string(axisNames[a]) + "Cuts";
        dec.cuts[a] = d.get<std::vector<double>>(key);
        const auto& c = dec.cuts[a];
        if (int(c.size()) != dec.n[a] + 1)
            d.fatal(key, "has " + std::to_string(c.size()) + " positions but n" + axisNames[a] + " = "
                             + std::to_string(dec.n[a]) + " needs " + std::to_string(dec.n[a] + 1));
        for (std::size_t i = 0; i < c.size(); ++i)
            if (!std::isfinite(c[i]) || (i > 0 && c[i] < c[i - 1]))
                d.fatal(key, "expects finite positions in increasing order");
    }
    if (d.found("rebalance"))
        dec.rebalance = d.getCheck<double>("rebalance", [](double f) { return f >= 0 && f < 1e300; },
                                           "a fraction >= 0 (0: never)");
    return dec;
}

std::string Decomposition::dictionaryText() const
{
    std::ostringstream os;
    os << foamFileHeader("dictionary", "decomposition", "constant").toString() << "\n"
       << "// Written by decomposePar: processor p = ix + nx (iy + ny iz) owns the fluid in\n"
       << "// [xCuts[ix], xCuts[ix+1]) x [yCuts[iy], ...) x [zCuts[iz], ...) (outside: the nearest box).\n\n"
       << "numberOfSubdomains " << numberOfSubdomains << ";\n"
       << "n               (" << n[0] << " " << n[1] << " " << n[2] << ");\n";
    for (int a = 0; a < 3; ++a)
    {
        // Shortest exact form: read back, the cuts are the same doubles.
        os << axisNames[a] << "Cuts           (";
        for (std::size_t i = 0; i < cuts[a].size(); ++i) os << (i ? " " : "") << io::formatShortest(cuts[a][i]);
        os << ");\n";
    }
    os << "rebalance       " << io::formatShortest(rebalance) << ";\n";
    os << "\n// ************************************************************************* //\n";
    return os.str();
}
} // namespace sphFoam
