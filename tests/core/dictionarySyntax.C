// Dictionary parser: every syntax feature of OpenFOAM v1912 dictionaries.
#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>

using namespace sphFoam;

namespace
{
Dictionary P(const std::string& s) { return Dictionary::parse(s, "test.dict"); }
} // namespace

TEST(DictionarySyntax, FoamFileHeaderIsASubDictionary)
{
    const Dictionary d = P(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
        "    location \"system\";\n    object controlDict;\n}\nendTime 1;\n");
    ASSERT_TRUE(d.isDict("FoamFile"));
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("object"), "controlDict");
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("location"), "system");
    EXPECT_DOUBLE_EQ(d.subDict("FoamFile").get<double>("version"), 2.0);
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"FoamFile", "endTime"}));
}

TEST(DictionarySyntax, KeywordValueAndNumbers)
{
    const Dictionary d = P("a 1; b -3; c 1e-6; d .5; e 2.; f -1.5E+3; g 7;");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), -3);
    EXPECT_DOUBLE_EQ(d.get<double>("c"), 1e-6);
    EXPECT_DOUBLE_EQ(d.get<double>("d"), 0.5);
    EXPECT_DOUBLE_EQ(d.get<double>("e"), 2.0);
    EXPECT_DOUBLE_EQ(d.get<double>("f"), -1500.0);
    EXPECT_EQ(d.get<long>("g"), 7L);
    EXPECT_EQ(d.get<unsigned>("g"), 7u);
    EXPECT_FLOAT_EQ(d.get<float>("d"), 0.5f);
    EXPECT_DOUBLE_EQ(d.get<double>("a"), 1.0);   // an integer is a scalar too
    EXPECT_TRUE(d.findEntry("a")->tokens()[0].integer);
    EXPECT_FALSE(d.findEntry("e")->tokens()[0].integer);
}

TEST(DictionarySyntax, NestedDictionaries)
{
    const Dictionary d = P("a { b { c 3; } d 4; }\ne 5;");
    ASSERT_TRUE(d.isDict("a"));
    const Dictionary& a = d.subDict("a");
    EXPECT_EQ(a.subDict("b").get<int>("c"), 3);
    EXPECT_EQ(a.get<int>("d"), 4);
    EXPECT_EQ(a.parent(), &d);
    EXPECT_EQ(a.subDict("b").parent(), &a);
    EXPECT_EQ(a.subDict("b").name(), "a.b");
    EXPECT_EQ(a.line(), 1);
    EXPECT_EQ(d.findEntry("e")->line(), 2);
    EXPECT_FALSE(d.isDict("e"));
    EXPECT_EQ(d.findDict("e"), nullptr);
}

TEST(DictionarySyntax, ListsPlainCountedUniform)
{
    const Dictionary d = P("a (1 2 3); b 3(4 5 6); c 4{0.5}; d (); e 0(); f (x y \"z w\");\n"
                           "g ((0 0 0) (1 2 3)); h 2((1 1 1) (2 2 2)); i 2{(1 0 0)};");
    EXPECT_EQ(d.get<std::vector<int>>("a"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<double>>("b"), (std::vector<double>{4, 5, 6}));
    EXPECT_EQ(d.get<std::vector<double>>("c"), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
    EXPECT_TRUE(d.get<std::vector<double>>("d").empty());
    EXPECT_TRUE(d.get<std::vector<int>>("e").empty());
    EXPECT_EQ(d.get<std::vector<std::string>>("f"), (std::vector<std::string>{"x", "y", "z w"}));
    const auto g = d.get<std::vector<dvec>>("g");
    ASSERT_EQ(g.size(), 2u);
    EXPECT_DOUBLE_EQ(g[1].z, 3);
    EXPECT_EQ(d.get<std::vector<dvec>>("h").size(), 2u);
    const auto i = d.get<std::vector<dvec>>("i");
    ASSERT_EQ(i.size(), 2u);
    EXPECT_DOUBLE_EQ(i[1].x, 1);
}

TEST(DictionarySyntax, NestedMixedListKeepsTokens)
{
    const Dictionary d = P("a (1 (b c) \"s\" (2 (3)));");
    const auto& t = d.findEntry("a")->tokens();
    ASSERT_EQ(t.size(), 14u);
    EXPECT_TRUE(t[0].isPunct('('));
    EXPECT_EQ(t[3].text, "b");
    EXPECT_EQ(t[6].kind, Token::Kind::string);
}

TEST(DictionarySyntax, Vectors)
{
    const Dictionary d = P("g (0 0 -9.81); o (1e-3 .5 2);");
    const dvec g = d.get<dvec>("g");
    EXPECT_DOUBLE_EQ(g.x, 0);
    EXPECT_DOUBLE_EQ(g.z, -9.81);
    EXPECT_DOUBLE_EQ(d.get<dvec>("o").y, 0.5);
}

TEST(DictionarySyntax, QuotedStringsWithEscapes)
{
    const Dictionary d = P("a \"hello world\"; b \"say \\\"hi\\\"\"; c \"x\\ty\"; d \"a//b /* c */\"; e \"$x #include\";");
    EXPECT_EQ(d.get<std::string>("a"), "hello world");
    EXPECT_EQ(d.get<std::string>("b"), "say \"hi\"");
    EXPECT_EQ(d.get<std::string>("c"), "x\\ty");   // OpenFOAM keeps other backslashes
    EXPECT_EQ(d.get<std::string>("d"), "a//b /* c */");
    EXPECT_EQ(d.get<std::string>("e"), "$x #include");   // no expansion inside strings
    EXPECT_EQ(d.findEntry("a")->tokens()[0].kind, Token::Kind::string);
}

TEST(DictionarySyntax, QuotedKeyword)
{
    const Dictionary d = P("\"my key\" 1; \"l.m\" 2;");
    EXPECT_EQ(d.get<int>("my key"), 1);
    EXPECT_EQ(d.get<int>("l.m"), 2);
}

TEST(DictionarySyntax, WordsWithPunctuation)
{
    const Dictionary d = P("div(phi,U) Gauss linear;\nlaplacian(nu,U) Gauss linear corrected;\n"
                           "w a.b:c_d-e+f<g>,h; p ../x/y; t List<scalar>;");
    ASSERT_TRUE(d.found("div(phi,U)"));
    const auto& t = d.findEntry("div(phi,U)")->tokens();
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].text, "Gauss");
    EXPECT_TRUE(d.found("laplacian(nu,U)"));
    EXPECT_EQ(d.get<std::string>("w"), "a.b:c_d-e+f<g>,h");
    EXPECT_EQ(d.get<std::string>("p"), "../x/y");
    EXPECT_EQ(d.get<std::string>("t"), "List<scalar>");
}

TEST(DictionarySyntax, WordInsideListEndsAtClosingParen)
{
    const Dictionary d = P("a (b c); f (div(phi,U) x);");
    EXPECT_EQ(d.get<std::vector<std::string>>("a"), (std::vector<std::string>{"b", "c"}));
    EXPECT_EQ(d.get<std::vector<std::string>>("f"), (std::vector<std::string>{"div(phi,U)", "x"}));
}

TEST(DictionarySyntax, Switches)
{
    const Dictionary d = P("a true; b false; c on; d off; e yes; f no; g y; h n; i none; j 1; k 0;");
    for (const char* k : {"a", "c", "e", "g", "j"}) EXPECT_TRUE(d.get<bool>(k)) << k;
    for (const char* k : {"b", "d", "f", "h", "i", "k"}) EXPECT_FALSE(d.get<bool>(k)) << k;
}

TEST(DictionarySyntax, Dimensions)
{
    const Dictionary d = P("dimensions [0 1 -1 0 0 0 0]; short [1 -3 0 0 0];");
    const DimensionSet s = d.get<DimensionSet>("dimensions");
    EXPECT_EQ(s.exponents, (std::array<double, 7>{0, 1, -1, 0, 0, 0, 0}));
    EXPECT_DOUBLE_EQ(d.get<DimensionSet>("short").exponents[1], -3);
}

TEST(DictionarySyntax, DimensionedScalars)
{
    const Dictionary d = P("nu [0 2 -1 0 0 0 0] 1e-6;\nrho rho [1 -3 0 0 0 0 0] 1000;\nmu 0.1;");
    EXPECT_DOUBLE_EQ(d.get<double>("nu"), 1e-6);
    EXPECT_DOUBLE_EQ(d.get<double>("rho"), 1000);
    EXPECT_DOUBLE_EQ(d.get<DimensionSet>("nu").exponents[2], -1);
    EXPECT_DOUBLE_EQ(d.get<DimensionSet>("rho").exponents[0], 1);
    EXPECT_DOUBLE_EQ(d.get<double>("mu"), 0.1);
}

TEST(DictionarySyntax, Comments)
{
    const Dictionary d = P("// line comment\na 1; // trailing\n/* block\n comment */ b /* inline */ 2;\n"
                           "c 3;/**/d 4;\n/* ** / */ e 5;");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 2);
    EXPECT_EQ(d.findEntry("b")->line(), 4);
    EXPECT_EQ(d.get<int>("d"), 4);
    EXPECT_EQ(d.get<int>("e"), 5);
}

TEST(DictionarySyntax, EmptyEntryIsAllowed)
{
    const Dictionary d = P("a;\nb 1;");
    ASSERT_TRUE(d.found("a"));
    EXPECT_TRUE(d.findEntry("a")->tokens().empty());
    EXPECT_EQ(d.get<int>("b"), 1);
}

TEST(DictionarySyntax, StraySemicolonsAreIgnored)
{
    const Dictionary d = P("a 1;; ; b { c 2;; };");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.subDict("b").get<int>("c"), 2);
}

TEST(DictionarySyntax, MultiLineValues)
{
    const Dictionary d = P("vertices\n(\n    (0 0 0)\n    (1 0 0)\n);\n"
                           "kw\n    Gauss linear;\nv (1\n 2\n 3);");
    EXPECT_EQ(d.get<std::vector<dvec>>("vertices").size(), 2u);
    EXPECT_EQ(d.findEntry("kw")->tokens().size(), 2u);
    EXPECT_DOUBLE_EQ(d.get<dvec>("v").z, 3);
}

TEST(DictionarySyntax, InputModeIsIgnored)
{
    const Dictionary d = P("#inputMode merge\na 1;");
    EXPECT_EQ(d.get<int>("a"), 1);
}

TEST(DictionarySyntax, TokensKeepFileAndLine)
{
    const Dictionary d = P("a\n1;\nb (1\n2);");
    EXPECT_EQ(d.findEntry("a")->tokens()[0].line, 2);
    EXPECT_EQ(d.findEntry("a")->tokens()[0].file, "test.dict");
    EXPECT_EQ(d.findEntry("b")->tokens()[2].line, 4);
}

TEST(DictionarySyntax, GetOrDefaultAndGetCheck)
{
    const Dictionary d = P("dx 0.1; scheme Wendland;");
    EXPECT_DOUBLE_EQ(d.getOrDefault<double>("dx", 2), 0.1);
    EXPECT_DOUBLE_EQ(d.getOrDefault<double>("dy", 2), 2);
    EXPECT_EQ(d.getOrDefault<std::string>("k", "x"), "x");
    EXPECT_DOUBLE_EQ(d.getCheck<double>("dx", [](double v) { return v > 0; }, "a positive scalar"), 0.1);
    EXPECT_EQ(d.getWord("scheme", {"cubic", "Wendland"}), "Wendland");
    EXPECT_EQ(d.getWordOrDefault("kernel", {"cubic", "Wendland"}, "cubic"), "cubic");
}
