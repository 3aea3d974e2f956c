// Dictionary parser: directives and $variable expansion (OpenFOAM v1912 rules).
#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>

#include <string>

using namespace sphFoam;

namespace
{
const std::string valid = std::string(SPHFOAM_TEST_DATA) + "/dictionaries/valid/";
Dictionary P(const std::string& s) { return Dictionary::parse(s, valid + "inline"); }
std::string text(const Dictionary& d, const std::string& k)
{
    std::string s;
    for (const Token& t : d.lookupEntry(k).tokens()) s += (s.empty() ? "" : " ") + t.text;
    return s;
}
} // namespace

TEST(DictionaryExpansion, VariableSearchesParentScopes)
{
    const Dictionary d = P("x 1; a { b { c $x; } }");
    EXPECT_EQ(d.subDict("a").subDict("b").get<int>("c"), 1);
}

TEST(DictionaryExpansion, InnerScopeShadowsOuter)
{
    const Dictionary d = P("x 1; a { x 2; c $x; d $..x; } e $x;");
    EXPECT_EQ(d.subDict("a").get<int>("c"), 2);
    EXPECT_EQ(d.subDict("a").get<int>("d"), 1);
    EXPECT_EQ(d.get<int>("e"), 1);
}

TEST(DictionaryExpansion, ScopedDotVariable)
{
    const Dictionary d = P("a { b 3; c { d 4; } } x $a.b; y $a.c.d;");
    EXPECT_EQ(d.get<int>("x"), 3);
    EXPECT_EQ(d.get<int>("y"), 4);
}

TEST(DictionaryExpansion, ScopedDotVariableIsNotSearchedInParents)
{
    // as OpenFOAM v1912: the first part of a.b is looked up in the current scope only
    EXPECT_THROW(P("a { b 1; } s { t $a.b; }"), FatalIOError);
    const Dictionary d = P("a { b 1; } s { t $:a.b; u $..a.b; }");
    EXPECT_EQ(d.subDict("s").get<int>("t"), 1);
    EXPECT_EQ(d.subDict("s").get<int>("u"), 1);
}

TEST(DictionaryExpansion, TopLevelColonVariable)
{
    const Dictionary d = P("x 1; a { x 2; b { y $:x; z ${:x}; } }");
    EXPECT_EQ(d.subDict("a").subDict("b").get<int>("y"), 1);
    EXPECT_EQ(d.subDict("a").subDict("b").get<int>("z"), 1);
}

TEST(DictionaryExpansion, ParentDotsVariable)
{
    const Dictionary d = P("x 1; a { x 2; b { x 3; p $..x; g $...x; h $.x; } }");
    const Dictionary& b = d.subDict("a").subDict("b");
    EXPECT_EQ(b.get<int>("p"), 2);
    EXPECT_EQ(b.get<int>("g"), 1);
    EXPECT_EQ(b.get<int>("h"), 3);
    EXPECT_THROW(P("a { p $....x; }"), FatalIOError);   // above the top level
}

TEST(DictionaryExpansion, BracedVariable)
{
    const Dictionary d = P("a { b 5; } x ${a.b}; y (${a.b} 2);");
    EXPECT_EQ(d.get<int>("x"), 5);
    EXPECT_EQ(d.get<std::vector<int>>("y"), (std::vector<int>{5, 2}));
}

TEST(DictionaryExpansion, VariableTokensAreSpliced)
{
    const Dictionary d = P("g (0 0 -9.81); s Gauss linear; a $g; b $s corrected; c ($g $g);");
    EXPECT_DOUBLE_EQ(d.get<dvec>("a").z, -9.81);
    EXPECT_EQ(text(d, "b"), "Gauss linear corrected");
    EXPECT_EQ(d.get<std::vector<dvec>>("c").size(), 2u);
}

TEST(DictionaryExpansion, VariableIsExpandedAtParseTime)
{
    const Dictionary d = P("x 1; y $x; #remove x\nx 2; z $x;");
    EXPECT_EQ(d.get<int>("y"), 1);
    EXPECT_EQ(d.get<int>("z"), 2);
}

TEST(DictionaryExpansion, DictMergeAtKeywordPosition)
{
    const Dictionary d = P("base { a 1; b 2; s { x 1; y 2; } }\n"
                           "d { $base; b 3; s { y 4; } c 5; }");
    const Dictionary& x = d.subDict("d");
    EXPECT_EQ(x.toc(), (std::vector<std::string>{"a", "b", "s", "c"}));
    EXPECT_EQ(x.get<int>("a"), 1);
    EXPECT_EQ(x.get<int>("b"), 3);
    EXPECT_EQ(x.subDict("s").get<int>("x"), 1);
    EXPECT_EQ(x.subDict("s").get<int>("y"), 4);
    EXPECT_EQ(x.subDict("s").parent(), &x);
    EXPECT_EQ(d.subDict("base").get<int>("b"), 2);   // the source is untouched
}

TEST(DictionaryExpansion, DictMergeAtTopLevelAndScoped)
{
    const Dictionary d = P("a { s { x 1; } } $a.s; y 2;");
    EXPECT_EQ(d.get<int>("x"), 1);
    EXPECT_EQ(d.get<int>("y"), 2);
}

TEST(DictionaryExpansion, KeywordDictVariableCopiesTheDictionary)
{
    // sphFoam: `kw $dict;` makes kw a copy of dict (OpenFOAM v1912 splices its text)
    const Dictionary d = P("a { x 1; s { y 2; } } b $a; c { d $..a; }");
    ASSERT_TRUE(d.isDict("b"));
    EXPECT_EQ(d.subDict("b").get<int>("x"), 1);
    EXPECT_EQ(d.subDict("b").subDict("s").get<int>("y"), 2);
    EXPECT_EQ(d.subDict("b").parent(), &d);
    EXPECT_EQ(d.subDict("b").subDict("s").name(), "b.s");
    EXPECT_EQ(d.subDict("c").subDict("d").get<int>("x"), 1);
}

TEST(DictionaryExpansion, DottedKeywordFallback)
{
    const Dictionary d = P("\"a.b\" 3; x $a.b;");
    EXPECT_EQ(d.get<int>("x"), 3);
}

TEST(DictionaryExpansion, StringsAreNotExpanded)
{
    const Dictionary d = P("x 1; s \"$x\";");
    EXPECT_EQ(d.get<std::string>("s"), "$x");
}

TEST(DictionaryExpansion, IncludeRelativeToIncludingFile)
{
    const Dictionary d = P("b 2;\n#include \"include/defaults\"\nc $fromDefaults;");
    EXPECT_EQ(d.get<int>("b"), 20);                  // included entry overrides in place
    EXPECT_EQ(d.toc()[0], "b");
    EXPECT_FALSE(d.found("FoamFile"));               // an included header is dropped
    EXPECT_EQ(d.get<std::vector<int>>("c"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.findEntry("fromDefaults")->file(), valid + "include/defaults");
}

TEST(DictionaryExpansion, IncludeInsideSubDictionaryThenOverride)
{
    const Dictionary d = P("s { #include \"include/solverDefaults\"\n tolerance 1e-8; }");
    EXPECT_EQ(d.subDict("s").get<std::string>("type"), "GAMG");
    EXPECT_DOUBLE_EQ(d.subDict("s").get<double>("tolerance"), 1e-8);
    EXPECT_EQ(d.subDict("s").get<int>("nSweeps"), 2);
}

TEST(DictionaryExpansion, IncludedSubDictionariesMerge)
{
    const Dictionary d = P("#include \"include/defaults\"\nsolverSettings { tolerance 1e-9; }");
    EXPECT_EQ(d.subDict("solverSettings").get<std::string>("type"), "PCG");
    EXPECT_DOUBLE_EQ(d.subDict("solverSettings").get<double>("tolerance"), 1e-9);
}

TEST(DictionaryExpansion, IncludeIfPresent)
{
    const Dictionary d = P("#includeIfPresent \"include/none\"\n#includeIfPresent \"include/optional\"\na 1;");
    EXPECT_TRUE(d.get<bool>("optional"));
    EXPECT_EQ(d.get<int>("a"), 1);
}

TEST(DictionaryExpansion, RemoveOneAndList)
{
    const Dictionary d = P("a 1; b 2; c 3; d { } #remove a\n#remove (b d)\ne 4;");
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"c", "e"}));
}

TEST(DictionaryExpansion, RemovedKeywordMayBeWrittenAgain)
{
    const Dictionary d = P("a 1; #remove a\na 2;");
    EXPECT_EQ(d.get<int>("a"), 2);
}

TEST(DictionaryExpansion, SampleFiles)
{
    const Dictionary v = Dictionary::read(valid + "variables");
    const Dictionary& inner = v.subDict("fluid").subDict("inner");
    EXPECT_DOUBLE_EQ(inner.get<double>("h"), 0.02);
    EXPECT_DOUBLE_EQ(inner.get<double>("hp"), 1000);
    EXPECT_DOUBLE_EQ(inner.get<double>("hpp"), 0.02);
    EXPECT_DOUBLE_EQ(inner.get<double>("top"), 1000);
    EXPECT_EQ(inner.get<std::vector<int>>("braced"), (std::vector<int>{10, 20}));
    EXPECT_EQ(inner.get<std::vector<int>>("dotted"), (std::vector<int>{10, 20}));
    EXPECT_EQ(inner.get<int>("here"), 2);
    EXPECT_DOUBLE_EQ(v.subDict("fluid").get<double>("scoped"), 0.02);
    EXPECT_EQ(v.get<std::vector<std::string>>("inList"), (std::vector<std::string>{"a", "water", "b"}));

    const Dictionary d = Dictionary::read(valid + "directives");
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"FoamFile", "a", "b", "fromDefaults", "solverSettings",
                                                 "optional", "more", "d", "solver"}));
    EXPECT_EQ(d.subDict("solver").get<int>("maxIter"), 1);
    EXPECT_DOUBLE_EQ(d.subDict("solver").get<double>("tolerance"), 1e-8);

    const Dictionary m = Dictionary::read(valid + "merging");
    EXPECT_EQ(m.subDict("other").toc(), (std::vector<std::string>{"before", "x", "y"}));
    EXPECT_EQ(m.subDict("other").get<int>("x"), 10);
    EXPECT_EQ(m.subDict("derived").subDict("sub").get<int>("z"), 4);
}
