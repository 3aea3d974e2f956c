// Decomposition: owners and boxes of the simple and balanced methods, the
// constant/decomposition round trip, and every bad decomposeParDict entry
// refused with its file, line and keyword.
#include "Decomposition.H"

#include "ParticleSet.H"
#include "dictionary/Dictionary.H"
#include "error/error.H"
#include "case/SceneParameters.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace sphFoam;
namespace fs = std::filesystem;

namespace
{
//- A 2-D domain 4 m x 2 m (x-z plane), or a 3-D box 4 x 2 x 2.
SceneParameters scene(int dimension)
{
    SceneParameters s;
    s.dimension = dimension;
    s.lower = dvec(0, 0, 0);
    s.upper = dvec(4, dimension == 3 ? 2 : 0, 2);
    return s;
}

//- Lattice columns at x = 0.05 + 0.1 i (i = 0..9): column i holds 10 - i particles.
ParticleSet unevenColumns()
{
    ParticleSet f("fluid");
    std::int64_t id = 0;
    for (int i = 0; i < 10; ++i)
        for (int k = 0; k < 10 - i; ++k) f.push_back(dvec(0.05 + 0.1 * i, 0, 0.05 + 0.1 * k), rvec(), 1000, 0, 1, -1, id++);
    return f;
}

Decomposition fromText(const std::string& text, const SceneParameters& s, const ParticleSet& fluid = ParticleSet())
{
    return Decomposition::fromDict(Dictionary::parse(text, "system/decomposeParDict"), s, fluid);
}

std::vector<int> counts(const Decomposition& d, const ParticleSet& f)
{
    std::vector<int> c(d.numberOfSubdomains, 0);
    for (const dvec& x : f.x) ++c[d.owner(x)];
    return c;
}

fs::path scratchFile(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("sphFoam-decompositionTest-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}
} // namespace

TEST(Decomposition, simpleCutsTheDomainBoxEqually)
{
    const Decomposition d = fromText("numberOfSubdomains 4; method simple; simpleCoeffs { n (2 1 2); }", scene(2));
    EXPECT_EQ(d.n, (std::array<int, 3>{2, 1, 2}));
    EXPECT_EQ(d.cuts[0], (std::vector<double>{0, 2, 4}));
    EXPECT_EQ(d.cuts[1], (std::vector<double>{0, 0}));
    EXPECT_EQ(d.cuts[2], (std::vector<double>{0, 1, 2}));
    // p = ix + nx (iy + ny iz)
    EXPECT_EQ(d.owner(dvec(1, 0, 0.5)), 0);
    EXPECT_EQ(d.owner(dvec(3, 0, 0.5)), 1);
    EXPECT_EQ(d.owner(dvec(1, 0, 1.5)), 2);
    EXPECT_EQ(d.owner(dvec(3, 0, 1.5)), 3);
    // On a cut: the box above. Outside the domain: the nearest box.
    EXPECT_EQ(d.owner(dvec(2, 0, 1)), 3);
    EXPECT_EQ(d.owner(dvec(-5, 0, -5)), 0);
    EXPECT_EQ(d.owner(dvec(50, 0, 50)), 3);
    EXPECT_EQ(d.owner(dvec(50, 0, -1)), 1);

    dvec lo, hi;
    d.box(3, lo, hi);
    EXPECT_EQ(lo.x, 2); EXPECT_EQ(lo.z, 1);
    EXPECT_EQ(hi.x, 4); EXPECT_EQ(hi.z, 2);
    d.box(2, lo, hi);
    EXPECT_EQ(lo.x, 0); EXPECT_EQ(hi.x, 2); EXPECT_EQ(lo.z, 1); EXPECT_EQ(hi.z, 2);
    EXPECT_THROW(d.box(4, lo, hi), FatalError);
    EXPECT_THROW(Decomposition().box(0, lo, hi), FatalError);   // no cuts: an error, not a crash
}

TEST(Decomposition, simpleIn3DNumbersXFastestThenYThenZ)
{
    const Decomposition d = fromText("numberOfSubdomains 8; method simple; simpleCoeffs { n (2 2 2); }", scene(3));
    for (int iz = 0; iz < 2; ++iz)
        for (int iy = 0; iy < 2; ++iy)
            for (int ix = 0; ix < 2; ++ix)
            {
                const int p = ix + 2 * (iy + 2 * iz);
                const dvec x(1 + 2 * ix, 0.5 + iy, 0.5 + iz);
                EXPECT_EQ(d.owner(x), p);
                dvec lo, hi;
                d.box(p, lo, hi);
                for (int a = 0; a < 3; ++a)
                {
                    EXPECT_LE(lo[a], x[a]);
                    EXPECT_LT(x[a], hi[a]);
                }
            }
}

TEST(Decomposition, balancedCutsBetweenColumnsAtEqualCounts)
{
    const ParticleSet f = unevenColumns();   // 55 particles: columns of 10, 9, 8, ...
    const Decomposition d = fromText("numberOfSubdomains 2; method balanced; balancedCoeffs { axis x; }", scene(2), f);
    EXPECT_EQ(d.n, (std::array<int, 3>{2, 1, 1}));
    ASSERT_EQ(d.cuts[0].size(), 3u);
    EXPECT_EQ(d.cuts[0].front(), 0);
    EXPECT_EQ(d.cuts[0].back(), 4);
    // 10 + 9 + 8 = 27 | 28: the cut half-way between the columns at 0.25 and 0.35.
    EXPECT_NEAR(d.cuts[0][1], 0.3, 1e-12);
    EXPECT_EQ(counts(d, f), (std::vector<int>{27, 28}));
    EXPECT_EQ(d.cuts[2], (std::vector<double>{0, 2}));

    // Four subdomains: every count within one column (10) of 55/4.
    const Decomposition d4 = fromText("numberOfSubdomains 4; method balanced; balancedCoeffs { axis x; }", scene(2), f);
    int total = 0;
    for (int c : counts(d4, f))
    {
        EXPECT_GT(c, 0);
        EXPECT_LT(std::abs(c - 55.0 / 4), 10);
        total += c;
    }
    EXPECT_EQ(total, 55);
    for (std::size_t i = 1; i < d4.cuts[0].size(); ++i) EXPECT_LT(d4.cuts[0][i - 1], d4.cuts[0][i]);
}

TEST(Decomposition, rebalanceDefaultsToATenthForBalancedAndMovesTheOneCutAxis)
{
    const ParticleSet f = unevenColumns();
    Decomposition d = fromText("numberOfSubdomains 2; method balanced; balancedCoeffs { axis x; }", scene(2), f);
    EXPECT_EQ(d.rebalance, 0.1);
    EXPECT_EQ(d.cutAxis(), 0);
    EXPECT_EQ(fromText("numberOfSubdomains 2; method simple; simpleCoeffs { n (2 1 1); }", scene(2), f).rebalance, 0.0);
    // Coordinates crowded to the right: the cut follows them, the ends stay.
    const std::vector<double> before = d.cuts[0];
    d.balanceAlong({0.1, 0.9, 1.0, 1.1, 1.2, 1.3});
    EXPECT_EQ(d.cuts[0].front(), before.front());
    EXPECT_EQ(d.cuts[0].back(), before.back());
    EXPECT_DOUBLE_EQ(d.cuts[0][1], 1.05);   // three on each side
}

TEST(Decomposition, balancedAlongZ)
{
    const ParticleSet f = unevenColumns();   // rows z = 0.05 + 0.1 k hold 10 - k particles too
    const Decomposition d = fromText("numberOfSubdomains 2; method balanced; balancedCoeffs { axis z; }", scene(2), f);
    EXPECT_EQ(d.n, (std::array<int, 3>{1, 1, 2}));
    EXPECT_NEAR(d.cuts[2][1], 0.3, 1e-12);
    EXPECT_EQ(counts(d, f), (std::vector<int>{27, 28}));
}

TEST(Decomposition, balancedWithTooFewColumnsLeavesTheLastSubdomainsEmpty)
{
    ParticleSet f("fluid");
    for (int k = 0; k < 5; ++k) f.push_back(dvec(1, 0, 0.1 * k), rvec(), 1000, 0, 1, -1, k);
    const Decomposition d = fromText("numberOfSubdomains 2; method balanced; balancedCoeffs { axis x; }", scene(2), f);
    EXPECT_EQ(counts(d, f), (std::vector<int>{5, 0}));   // decomposePar reports processor1
}

TEST(Decomposition, dictionaryTextReadsBackExactly)
{
    Decomposition d;
    d.numberOfSubdomains = 6;
    d.n = {3, 1, 2};
    d.cuts[0] = {-0.09, 0.1 + 0.2, 1.0 / 3.0, 5.09};
    d.cuts[1] = {0, 0};
    d.cuts[2] = {-1e-300, 0.7, 3.0000000000000004};
    d.rebalance = 0.05;
    const fs::path file = scratchFile("decomposition");
    std::ofstream(file) << d.dictionaryText();
    const Decomposition r = Decomposition::read(file);
    EXPECT_EQ(r.numberOfSubdomains, d.numberOfSubdomains);
    EXPECT_EQ(r.n, d.n);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(r.cuts[a], d.cuts[a]) << "axis " << a;   // the same doubles
    EXPECT_EQ(r.rebalance, d.rebalance);
    for (const dvec& x : {dvec(0.2, 0, 0.1), dvec(0.32, 0, 1), dvec(4, 0, 2.9)}) EXPECT_EQ(r.owner(x), d.owner(x));
    EXPECT_NE(d.dictionaryText().find("object          decomposition;"), std::string::npos);
    fs::remove_all(file.parent_path());
}

TEST(Decomposition, readRefusesAnInconsistentFile)
{
    const fs::path file = scratchFile("bad");
    const std::string good = "numberOfSubdomains 2;\nn (2 1 1);\nxCuts (0 1 2);\nyCuts (0 0);\nzCuts (0 1);\n";
    struct Case { std::string from, to, keyword; int line; };
    for (const Case& c : {Case{"numberOfSubdomains 2", "numberOfSubdomains 3", "n", 2},
                          Case{"xCuts (0 1 2)", "xCuts (0 2)", "xCuts", 3},
                          Case{"xCuts (0 1 2)", "xCuts (0 3 2)", "xCuts", 3},
                          Case{"zCuts (0 1)", "", "zCuts", 0}})
    {
        std::string text = good;
        text.replace(text.find(c.from), c.from.size(), c.to);
        std::ofstream(file) << text;
        try
        {
            Decomposition::read(file);
            ADD_FAILURE() << "accepted: " << text;
        }
        catch (const FatalIOError& e)
        {
            EXPECT_EQ(e.keyword(), c.keyword) << e.what();
            EXPECT_EQ(e.line(), c.line) << e.what();
            EXPECT_EQ(e.file(), file.string());
        }
    }
    EXPECT_THROW(Decomposition::read(file.parent_path() / "missing"), FatalError);
    fs::remove_all(file.parent_path());
}

TEST(Decomposition, processorDirName)
{
    EXPECT_EQ(processorDirName(0), "processor0");
    EXPECT_EQ(processorDirName(12), "processor12");
}

// --- Every bad system/decomposeParDict entry: FatalIOError at its file, line and keyword.

struct BadDict
{
    const char* name;
    const char* text;   //!< one entry a line: line numbers below count from 1
    int dimension;
    const char* keyword;
    int line;           //!< 0: a missing keyword, reported at the (top-level) dictionary
    std::vector<std::string> expect;
};

class BadDecomposeParDict : public ::testing::TestWithParam<BadDict> {};

TEST_P(BadDecomposeParDict, isAFatalIOErrorAtTheEntry)
{
    const BadDict& b = GetParam();
    try
    {
        fromText(b.text, scene(b.dimension), unevenColumns());
        ADD_FAILURE() << "accepted:\n" << b.text;
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), "system/decomposeParDict");
        EXPECT_EQ(e.keyword(), b.keyword) << e.what();
        EXPECT_EQ(e.line(), b.line) << e.what();
        const std::string what = e.what();
        for (const auto& f : b.expect) EXPECT_NE(what.find(f), std::string::npos) << "'" << f << "' in " << what;
    }
}

INSTANTIATE_TEST_SUITE_P(Entries, BadDecomposeParDict, ::testing::Values(
    BadDict{"missingNumberOfSubdomains", "method simple;\nsimpleCoeffs { n (2 1 1); }\n", 2,
            "numberOfSubdomains", 0, {"required"}},
    BadDict{"zeroSubdomains", "numberOfSubdomains 0;\nmethod simple;\nsimpleCoeffs { n (2 1 1); }\n", 2,
            "numberOfSubdomains", 1, {"positive"}},
    BadDict{"subdomainsNotANumber", "numberOfSubdomains two;\nmethod simple;\n", 2, "numberOfSubdomains", 1, {"two"}},
    BadDict{"missingMethod", "numberOfSubdomains 2;\nsimpleCoeffs { n (2 1 1); }\n", 2, "method", 0, {"required"}},
    BadDict{"unknownMethod", "numberOfSubdomains 2;\nmethod scotch;\n", 2, "method", 2, {"scotch", "simple", "balanced"}},
    BadDict{"missingSimpleCoeffs", "numberOfSubdomains 2;\nmethod simple;\n", 2, "simpleCoeffs", 0, {"n (2 1 1)"}},
    BadDict{"simpleCoeffsNotADict", "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs (2 1 1);\n", 2,
            "simpleCoeffs", 3, {"sub-dictionary"}},
    BadDict{"missingN", "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs\n{\n}\n", 2, "n", 4, {"required"}},
    BadDict{"nNotMatchingSubdomains", "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs\n{\n    n (2 2 1);\n}\n", 3,
            "n", 5, {"(2 2 1)", "4 subdomains", "numberOfSubdomains is 2"}},
    BadDict{"nTwoComponents", "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs\n{\n    n (2 1);\n}\n", 2, "n", 5,
            {"three positive"}},
    BadDict{"nZero", "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs\n{\n    n (2 0 1);\n}\n", 2, "n", 5,
            {"three positive"}},
    BadDict{"nyIn2D", "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs\n{\n    n (1 2 1);\n}\n", 2, "n", 5,
            {"2-D", "ny must be 1"}},
    BadDict{"missingBalancedCoeffs", "numberOfSubdomains 2;\nmethod balanced;\n", 2, "balancedCoeffs", 0,
            {"axis x"}},
    BadDict{"missingAxis", "numberOfSubdomains 2;\nmethod balanced;\nbalancedCoeffs\n{\n}\n", 2, "axis", 4, {"required"}},
    BadDict{"unknownAxis", "numberOfSubdomains 2;\nmethod balanced;\nbalancedCoeffs\n{\n    axis w;\n}\n", 2, "axis", 5,
            {"w", "x", "y", "z"}},
    BadDict{"axisYIn2D", "numberOfSubdomains 2;\nmethod balanced;\nbalancedCoeffs\n{\n    axis y;\n}\n", 2, "axis", 5,
            {"2-D", "x and z"}},
    BadDict{"negativeRebalance", "numberOfSubdomains 2;\nmethod balanced;\nbalancedCoeffs\n{\n    axis x;\n    rebalance -0.1;\n}\n",
            2, "rebalance", 6, {"fraction >= 0"}}),
    [](const ::testing::TestParamInfo<BadDict>& i) { return std::string(i.param.name); });

TEST(BadDecomposeParDictEntries, balancedWithoutFluid)
{
    try
    {
        fromText("numberOfSubdomains 2;\nmethod balanced;\nbalancedCoeffs { axis x; }\n", scene(2), ParticleSet());
        ADD_FAILURE() << "accepted an empty fluid";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "axis");
        EXPECT_EQ(e.line(), 3);
        EXPECT_NE(std::string(e.what()).find("no fluid particles"), std::string::npos) << e.what();
    }
}
