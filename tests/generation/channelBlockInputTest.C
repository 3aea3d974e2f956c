// The channel block's bad input: each class refused with a FatalIOError naming
// blockParticlesDict, the line the offending keyword is written on, and the
// keyword, saying what is valid (the application prints it and exits 1 before
// writing anything: tests/badInput). Particles the domain cannot hold (walls or
// water outside the box) are refused as the other blocks' are.
#include "ChannelCase.H"

#include <regex>
#include <sstream>

using namespace sphFoam;
using sphFoam::test::ChannelCase;

namespace
{
struct Refusal
{
    const char* name;
    std::string channel;     //!< the channel's body, one keyword a line
    const char* keyword;     //!< the keyword refused
    const char* fragment;    //!< part of the message
    void (*edit)(ChannelCase&) = nullptr;   //!< the rest of the case, changed
};

void PrintTo(const Refusal& r, std::ostream* os) { *os << r.name; }

const std::string base = "section trapezoidal;\nwidth 2;\nsideSlope 1.5;\ndepth 1;\nwallTop 1.5;";

//- The line of the dictionary text that writes `keyword` first (1-based), as
//  a whole word followed by a blank, ';' or the line's end.
int lineOf(const std::string& text, const std::string& keyword)
{
    const std::regex word("(^|[\\s{;])" + keyword + "(\\s|;|$)");
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
        if (std::regex_search(line, word)) return n;
    return -1;
}

std::vector<Refusal> refusals()
{
    return {
        {"wideSection", "section wide;\nwidth 2;\ndepth 1;", "section", "2-D design"},
        {"unknownSection", "section circular;\nwidth 2;\ndepth 1;", "section", "rectangular"},
        {"misspeltKeyword", base + "\nsideslope 1.5;", "sideslope", "not a channel keyword"},
        {"rectangleWithASlope", "section rectangular;\nwidth 2;\nsideSlope 1;\ndepth 1;", "sideSlope", "vertical walls"},
        {"negativeSlope", "section trapezoidal;\nwidth 2;\nsideSlope -1;\ndepth 1;", "sideSlope", "non-negative"},
        {"zeroWidth", "section rectangular;\nwidth 0;\ndepth 1;", "width", "positive bottom width"},
        {"narrowerThanAParticle", "section rectangular;\nwidth 0.01;\ndepth 1;", "width", "holds no particle"},
        {"depthNotWholeDx", "section rectangular;\nwidth 2;\ndepth 0.95;", "depth", "whole number of dx"},
        {"wallsBelowTheSurface", "section rectangular;\nwidth 2;\ndepth 1;\nwallTop 0.9;", "wallTop", "below the water"},
        {"wallPatchIsTheBed", base + "\nbedPatch bed;\nwallPatch bed;", "wallPatch", "separate patches"},
        {"velocityAndProfile", base + "\nvelocity (1 0 0);\nvelocityProfile { type logLaw; a 1; b 1; ks 0.01; }",
         "velocity", "both given"},
        {"profileWithABed", base + "\nvelocityProfile { type logLaw; a 1; b 1; ks 0.01; bed 0.2; }", "bed",
         "nearest wall"},
        {"periodicTrapezoid", base + "\nacrossWidth periodic;", "acrossWidth", "section rectangular",
         [](ChannelCase& c) { c.periodic = "x y"; }},
        {"periodicWidthNotThePeriod", "section rectangular;\nwidth 2;\ndepth 1;\nacrossWidth periodic;", "width",
         "period across the width", [](ChannelCase& c) { c.periodic = "x y"; c.yLower = -0.5; c.yUpper = 0.5; }},
        {"periodicWithAWallPatch", "section rectangular;\nwidth 1;\ndepth 1;\nacrossWidth periodic;\nwallPatch walls;",
         "wallPatch", "has none", [](ChannelCase& c) { c.periodic = "x y"; c.yLower = -0.5; c.yUpper = 0.5; }},
        {"wallsInAPeriodicDomain", "section rectangular;\nwidth 1;\ndepth 1;", "width", "periodic in y",
         [](ChannelCase& c) { c.periodic = "x y"; c.yLower = -0.5; c.yUpper = 0.5; }},
        {"notStreamwisePeriodic", base, "domain", "streamwise-periodic", [](ChannelCase& c) { c.periodic = ""; }},
        {"twoDimensional", base, "channel", "3-D block", [](ChannelCase& c) { c.dimension = 2; }},
        // Outside the domain box: the bed (|y| <= y0 = 1.05) past y = 1, the
        // walls' top past the box's, the water above it (wallTop its top).
        {"bedOutsideTheDomain", "section rectangular;\nwidth 2;\ndepth 1;", "width", "outside the domain box",
         [](ChannelCase& c) { c.yUpper = 1; }},
        {"wallsAboveTheDomain", base, "wallTop", "outside the domain box", [](ChannelCase& c) { c.zUpper = 1.2; }},
        // Without wallTop the walls reach the domain's top: their slope takes them past y = 3.
        {"slopedWallsOutsideTheDomain", "section trapezoidal;\nwidth 2;\nsideSlope 1.5;\ndepth 1;", "sideSlope",
         "outside the domain box", [](ChannelCase& c) { c.yUpper = 3; c.yLower = -3; }},
        {"waterAboveTheDomain", "section rectangular;\nwidth 2;\ndepth 1;", "depth", "the domain's top",
         [](ChannelCase& c) { c.zUpper = 0.9; }},
    };
}
} // namespace

class ChannelBlockRefuses : public ::testing::TestWithParam<Refusal> {};

TEST_P(ChannelBlockRefuses, namingFileLineAndKeyword)
{
    const Refusal& r = GetParam();
    ChannelCase c(std::string("refuses-") + r.name);
    c.channel = r.channel;
    if (r.edit) r.edit(c);
    try
    {
        c.generate();
        FAIL() << "accepted:\n" << c.dictText();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), r.keyword) << e.what();
        EXPECT_NE(e.file().find("system/blockParticlesDict"), std::string::npos) << e.what();
        EXPECT_EQ(e.line(), lineOf(c.dictText(), r.keyword)) << e.what() << "\n" << c.dictText();
        EXPECT_NE(std::string(e.what()).find(r.fragment), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Classes, ChannelBlockRefuses, ::testing::ValuesIn(refusals()),
                         [](const ::testing::TestParamInfo<Refusal>& i) { return std::string(i.param.name); });

//- The same dictionaries less the fault are accepted (a refusal above is the
//  fault's, not the case's).
TEST(ChannelBlockAccepts, theBaseCases)
{
    for (const char* periodic : {"x", "x y"})
    {
        ChannelCase c(std::string("accepts-") + (periodic[1] ? "periodic" : "walls"));
        c.periodic = periodic;
        if (periodic[1])
        {
            c.yLower = -0.5;
            c.yUpper = 0.5;
        }
        c.channel = periodic[1] ? "section rectangular;\nwidth 1;\ndepth 1;\nacrossWidth periodic;" : base;
        EXPECT_NO_THROW(c.generate()) << c.dictText();
    }
}
