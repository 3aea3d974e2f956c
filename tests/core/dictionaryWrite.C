// Dictionary writing: syntax that our parser (and foamDictionary, see
// tests/openfoam) reads back to the same values; editing; headers.
#include "dictionary/Dictionary.H"
#include "../openfoam/dictionaryCompare.H"

#include <gtest/gtest.h>

#include <sstream>

using namespace sphFoam;

namespace
{
const std::string valid = std::string(SPHFOAM_TEST_DATA) + "/dictionaries/valid/";
} // namespace

TEST(DictionaryWrite, RoundTripOfSampleFiles)
{
    for (const char* f : {"syntax", "variables", "directives", "merging"})
    {
        const Dictionary a = Dictionary::read(valid + f);
        const std::string text = a.toString();
        const Dictionary b = Dictionary::parse(text, valid + "written");
        EXPECT_EQ(sphFoamTest::compareDicts(a, b, 0.0, false), "") << f << ":\n" << text;
        EXPECT_EQ(b.toString(), text) << f;   // writing is idempotent
    }
}

TEST(DictionaryWrite, RoundTripOfTrickyTokens)
{
    const Dictionary a = Dictionary::parse(
        "s \"quote \\\" and \\\\ backslash\"; \"key with space\" 1; w div(phi,U); l 3(1 2 3); u 2{(0 0 1)};\n"
        "e; m (a (b \"c d\") [1 2]); n -1e-300; k 42;", "t");
    const Dictionary b = Dictionary::parse(a.toString(), "t2");
    EXPECT_EQ(sphFoamTest::compareDicts(a, b, 0.0, false), "") << a.toString();
    EXPECT_EQ(b.get<std::string>("s"), a.get<std::string>("s"));
}

TEST(DictionaryWrite, LayoutLikeOpenFOAM)
{
    const Dictionary d = Dictionary::parse("dx 0.1; veryLongKeywordName 1; s { a (1 2 3); } e;", "t");
    EXPECT_EQ(d.toString(),
              "dx              0.1;\n"
              "veryLongKeywordName 1;\n"
              "\n"
              "s\n"
              "{\n"
              "    a               (1 2 3);\n"
              "}\n"
              "\n"
              "e;\n");
}

TEST(DictionaryWrite, SetAndEdit)
{
    Dictionary d("edited");
    d.set("dx", 0.1);
    d.set("third", 1.0 / 3.0);
    d.set("g", dvec(0, 0, -9.81));
    d.set("scheme", "Gauss linear");
    Dictionary& s = d.setDict("solver");
    s.set("tol", 1e-6);
    s.setDict("inner").set("n", "3");
    EXPECT_EQ(d.subDict("solver").subDict("inner").name(), "solver.inner");
    EXPECT_EQ(d.subDict("solver").parent(), &d);
    d.set("dx", "0.2");     // replaces in place
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"dx", "third", "g", "scheme", "solver"}));
    EXPECT_THROW(d.set("bad", "1; x 2"), FatalIOError);
    EXPECT_THROW(d.set("bad", "(1 2"), FatalIOError);

    const Dictionary r = Dictionary::parse(d.toString(), "re");
    EXPECT_DOUBLE_EQ(r.get<double>("dx"), 0.2);
    EXPECT_EQ(r.get<double>("third"), 1.0 / 3.0);    // exact round trip
    EXPECT_DOUBLE_EQ(r.get<dvec>("g").z, -9.81);
    EXPECT_EQ(r.subDict("solver").subDict("inner").get<int>("n"), 3);
    EXPECT_EQ(r.findEntry("g")->tokens().size(), 5u);

    EXPECT_TRUE(d.remove("scheme"));
    EXPECT_FALSE(d.remove("scheme"));
    EXPECT_FALSE(d.found("scheme"));
    d.setDict("solver");    // replaced by an empty one
    EXPECT_TRUE(d.subDict("solver").entries().empty());
}

TEST(DictionaryWrite, CopyAndMoveKeepParents)
{
    Dictionary a = Dictionary::parse("s { t { x 1; } }", "t");
    Dictionary b(a);
    EXPECT_EQ(b.subDict("s").parent(), &b);
    EXPECT_EQ(b.subDict("s").subDict("t").parent(), &b.subDict("s"));
    Dictionary c(std::move(a));
    EXPECT_EQ(c.subDict("s").parent(), &c);
    Dictionary e;
    e = c;
    EXPECT_EQ(e.subDict("s").parent(), &e);
    EXPECT_EQ(e.subDict("s").subDict("t").get<int>("x"), 1);
}

TEST(DictionaryWrite, FormatScalar)
{
    EXPECT_EQ(formatScalar(1e-6), "1e-06");
    EXPECT_EQ(formatScalar(0.1), "0.1");
    EXPECT_EQ(formatScalar(2.0), "2");
    EXPECT_EQ(formatScalar(1.0 / 3.0), "0.333333");
    EXPECT_EQ(formatScalar(1.0 / 3.0, 12), "0.333333333333");
    EXPECT_EQ(formatScalar(123456789.0), "1.23457e+08");
}

TEST(DictionaryWrite, FoamFileHeader)
{
    Dictionary d = foamFileHeader("dictionary", "controlDict", "system");
    d.set("endTime", 1.0);
    const Dictionary r = Dictionary::parse(d.toString(), "h");
    const Dictionary& h = r.subDict("FoamFile");
    EXPECT_EQ(h.toc(), (std::vector<std::string>{"version", "format", "class", "location", "object"}));
    EXPECT_EQ(h.get<std::string>("format"), "ascii");
    EXPECT_EQ(h.get<std::string>("class"), "dictionary");
    EXPECT_EQ(h.get<std::string>("location"), "system");
    EXPECT_EQ(h.findEntry("location")->tokens()[0].kind, Token::Kind::string);
    EXPECT_EQ(h.get<std::string>("object"), "controlDict");
    EXPECT_DOUBLE_EQ(r.get<double>("endTime"), 1.0);
    EXPECT_FALSE(foamFileHeader("volScalarField", "p").subDict("FoamFile").found("location"));
}
