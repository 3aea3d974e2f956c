#include "fields/FieldFile.H"
#include "util/NumberFormat.H"

#include "error/error.H"
#include "ioTestUtil.H"

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>

using namespace sphFoam;
using namespace sphFoam::io;
namespace fs = std::filesystem;

namespace
{
std::vector<double> trickyScalars()
{
    return {0.0,
            -0.0,
            1.0,
            -1.0,
            M_PI,
            1.0 / 3.0,
            std::numeric_limits<double>::denorm_min(),
            -std::numeric_limits<double>::denorm_min(),
            DBL_MIN / 3.0,  // denormal
            DBL_MIN,
            DBL_MAX,
            -DBL_MAX,
            DBL_EPSILON,
            1e-300,
            123456789.123456789,
            std::numeric_limits<double>::infinity(),
            std::nextafter(1.0, 2.0)};
}

bool bitwiseEqual(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
} // namespace

TEST(FieldFile, ScalarBinaryRoundTripIsBitwiseExact)
{
    ioTest::ScratchDir dir;
    const auto v = trickyScalars();
    const fs::path f = dir.path() / "rho";
    writeScalarField(f, "0/lagrangian/fluid", v, StreamFormat::binary);
    const FieldData d = readFieldFile(f);
    EXPECT_EQ(d.kind, FieldKind::scalar);
    EXPECT_EQ(d.header.format, StreamFormat::binary);
    EXPECT_EQ(d.header.object, "rho");
    EXPECT_EQ(d.header.location, "0/lagrangian/fluid");
    ASSERT_EQ(d.scalars.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i) EXPECT_TRUE(bitwiseEqual(d.scalars[i], v[i])) << i;
    EXPECT_TRUE(std::signbit(d.scalars[1]));
}

TEST(FieldFile, NanSurvivesBinary)
{
    ioTest::ScratchDir dir;
    const std::vector<double> v{std::numeric_limits<double>::quiet_NaN(), 1.0};
    writeScalarField(dir.path() / "p", "0/lagrangian/fluid", v, StreamFormat::binary);
    const FieldData d = readFieldFile(dir.path() / "p");
    ASSERT_EQ(d.scalars.size(), 2u);
    EXPECT_TRUE(bitwiseEqual(d.scalars[0], v[0]));
}

TEST(FieldFile, VectorBinaryRoundTripIsBitwiseExact)
{
    ioTest::ScratchDir dir;
    const auto s = trickyScalars();
    std::vector<dvec> v;
    for (std::size_t i = 0; i + 2 < s.size(); ++i) v.emplace_back(s[i], s[i + 1], s[i + 2]);
    const fs::path f = dir.path() / "U";
    writeVectorField(f, "1/lagrangian/fluid", v, StreamFormat::binary);
    const FieldData d = readFieldFile(f);
    EXPECT_EQ(d.kind, FieldKind::vector);
    ASSERT_EQ(d.vectors.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        EXPECT_TRUE(bitwiseEqual(d.vectors[i].x, v[i].x));
        EXPECT_TRUE(bitwiseEqual(d.vectors[i].y, v[i].y));
        EXPECT_TRUE(bitwiseEqual(d.vectors[i].z, v[i].z));
    }
}

TEST(FieldFile, LabelRoundTripBothFormats)
{
    ioTest::ScratchDir dir;
    const std::vector<int> v{0, 1, -1, 7, INT_MAX, INT_MIN, 42};
    for (StreamFormat fmt : {StreamFormat::ascii, StreamFormat::binary})
    {
        const fs::path f = dir.path() / (std::string("patch.") + formatName(fmt));
        writeLabelField(f, "0/lagrangian/boundary", v, fmt);
        const FieldData d = readFieldFile(f);
        EXPECT_EQ(d.kind, FieldKind::label);
        EXPECT_EQ(d.header.format, fmt);
        EXPECT_EQ(d.labels, v);
    }
}

TEST(FieldFile, AsciiRoundTripToPrecision)
{
    ioTest::ScratchDir dir;
    std::vector<double> v;
    for (int i = 0; i < 200; ++i) v.push_back(std::sin(0.37 * i) * std::pow(10.0, (i % 21) - 10));
    v.push_back(-0.0);
    v.push_back(std::numeric_limits<double>::denorm_min());
    for (int prec : {3, 6, 10, 17})
    {
        const fs::path f = dir.path() / ("p" + std::to_string(prec));
        writeScalarField(f, "0/lagrangian/fluid", v, StreamFormat::ascii, prec);
        const FieldData d = readFieldFile(f);
        ASSERT_EQ(d.scalars.size(), v.size());
        const double tol = 0.5 * std::pow(10.0, 1 - prec) * (1 + 1e-12);
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            // exactly what %.<prec>g gives, and within half a unit of the last digit
            EXPECT_EQ(d.scalars[i], std::strtod(formatGeneral(v[i], prec).c_str(), nullptr));
            if (std::abs(v[i]) >= DBL_MIN)
            {
                EXPECT_LE(std::abs(d.scalars[i] - v[i]), tol * std::abs(v[i])) << i;
            }
        }
        if (prec == 17)
        {
            for (std::size_t i = 0; i < v.size(); ++i) EXPECT_TRUE(bitwiseEqual(d.scalars[i], v[i])) << i;
        }
    }
}

TEST(FieldFile, AsciiVectorRoundTripToPrecision)
{
    ioTest::ScratchDir dir;
    std::vector<dvec> v{{0.1, 0.2, 0.3}, {-1e-7, 123.456789, 0}, {1.0 / 3, 2.0 / 3, -5.5}};
    writeVectorField(dir.path() / "positions", "0/lagrangian/fluid", v, StreamFormat::ascii, 8);
    const FieldData d = readFieldFile(dir.path() / "positions");
    ASSERT_EQ(d.vectors.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(d.vectors[i][c], v[i][c], 1e-8 * std::max(1.0, std::abs(v[i][c])));
    }
    const std::string text = ioTest::slurp(dir.path() / "positions");
    EXPECT_NE(text.find("\n3\n(\n(0.1 0.2 0.3)\n(-1e-07 123.45679 0)\n"), std::string::npos) << text;
}

TEST(FieldFile, HeaderAsOpenFOAMWritesIt)
{
    const std::string a = scalarFieldText("rho", "0.5/lagrangian/fluid", {1, 2.5, 3}, StreamFormat::ascii, 6);
    EXPECT_NE(a.find("FoamFile\n{\n"), std::string::npos);
    EXPECT_NE(a.find("    version     2.0;\n"), std::string::npos);
    EXPECT_NE(a.find("    format      ascii;\n"), std::string::npos);
    EXPECT_NE(a.find("    class       scalarField;\n"), std::string::npos);
    EXPECT_NE(a.find("    location    \"0.5/lagrangian/fluid\";\n"), std::string::npos);
    EXPECT_NE(a.find("    object      rho;\n"), std::string::npos);
    EXPECT_EQ(a.find("arch"), std::string::npos);
    EXPECT_NE(a.find("\n3\n(\n1\n2.5\n3\n)\n"), std::string::npos);

    const std::string b = scalarFieldText("rho", "0.5/lagrangian/fluid", {1, 2}, StreamFormat::binary);
    EXPECT_NE(b.find("    format      binary;\n"), std::string::npos);
    EXPECT_NE(b.find("    arch        \"LSB;label=32;scalar=64\";\n"), std::string::npos);
    const std::size_t open = b.find("\n2\n(");
    ASSERT_NE(open, std::string::npos);
    EXPECT_EQ(b[open + 4 + 16], ')');  // two raw doubles between the parentheses

    EXPECT_NE(vectorFieldText("U", "0", {}, StreamFormat::ascii).find("class       vectorField;"), std::string::npos);
    EXPECT_NE(labelFieldText("id", "0", {}, StreamFormat::ascii).find("class       labelField;"), std::string::npos);
}

TEST(FieldFile, ZeroLengthFields)
{
    ioTest::ScratchDir dir;
    for (StreamFormat fmt : {StreamFormat::ascii, StreamFormat::binary})
    {
        const std::string n = formatName(fmt);
        writeScalarField(dir.path() / ("s" + n), "0/lagrangian/fluid", {}, fmt);
        writeVectorField(dir.path() / ("v" + n), "0/lagrangian/fluid", {}, fmt);
        writeLabelField(dir.path() / ("l" + n), "0/lagrangian/fluid", {}, fmt);
        const FieldData s = readFieldFile(dir.path() / ("s" + n));
        const FieldData v = readFieldFile(dir.path() / ("v" + n));
        const FieldData l = readFieldFile(dir.path() / ("l" + n));
        EXPECT_EQ(s.kind, FieldKind::scalar);
        EXPECT_EQ(v.kind, FieldKind::vector);
        EXPECT_EQ(l.kind, FieldKind::label);
        EXPECT_EQ(s.size() + v.size() + l.size(), 0u);
    }
}

namespace
{
std::string headerOnly(const std::string& cls, const std::string& fmt = "ascii")
{
    std::string arch = fmt == "binary" ? "    arch \"LSB;label=32;scalar=64\";\n" : "";
    return "/* comment */\nFoamFile\n{\n    version 2.0;\n    format " + fmt + ";\n" + arch + "    class " + cls
         + ";\n    object f;\n}\n";
}
} // namespace

TEST(FieldFile, ReadsOpenFOAMListSpellings)
{
    const FieldData a = parseFieldFile(headerOnly("scalarField") + "3(1 2 3)\n// end\n", "a");
    EXPECT_EQ(a.scalars, (std::vector<double>{1, 2, 3}));
    const FieldData b = parseFieldFile(headerOnly("scalarField") + "4{0.5}\n", "b");
    EXPECT_EQ(b.scalars, (std::vector<double>(4, 0.5)));
    const FieldData c = parseFieldFile(headerOnly("labelField") + "(4 5)\n", "c");
    EXPECT_EQ(c.labels, (std::vector<int>{4, 5}));
    const FieldData d = parseFieldFile(headerOnly("vectorField") + "2{(1 2 3)}\n", "d");
    ASSERT_EQ(d.vectors.size(), 2u);
    EXPECT_EQ(d.vectors[1].z, 3.0);
    const FieldData e = parseFieldFile(headerOnly("vectorField") + "1\n(\n  ( 1  2 3 ) // c\n)\n", "e");
    ASSERT_EQ(e.vectors.size(), 1u);
    EXPECT_EQ(e.vectors[0].y, 2.0);
    const FieldData f = parseFieldFile(headerOnly("scalarField", "binary") + "\n0\n\n", "f");
    EXPECT_EQ(f.size(), 0u);
}

TEST(FieldFile, ReadsBinaryWithOtherArch)
{
    std::string h = headerOnly("labelField", "binary");
    h.replace(h.find("label=32"), 8, "label=64");
    std::string s = h + "\n2\n(";
    const long long v[2] = {-3, 9};
    s.append(reinterpret_cast<const char*>(v), sizeof(v));
    s += ")\n";
    const FieldData d = parseFieldFile(s, "x");
    EXPECT_EQ(d.labels, (std::vector<int>{-3, 9}));
}

TEST(FieldFile, MissingFileNamesIt)
{
    ioTest::ScratchDir dir;
    const fs::path f = dir.path() / "nothere";
    EXPECT_THROW(readFieldFile(f), FatalError);
    EXPECT_NE(ioTest::errorOf([&] { readFieldFile(f); }).find(f.string()), std::string::npos);
}

TEST(FieldFile, TruncatedBinaryIsAnError)
{
    ioTest::ScratchDir dir;
    const fs::path f = dir.path() / "rho";
    writeScalarField(f, "0/lagrangian/fluid", std::vector<double>(100, 1.5), StreamFormat::binary);
    std::string s = ioTest::slurp(f);
    ioTest::spit(f, s.substr(0, s.size() - 300));
    EXPECT_THROW(readFieldFile(f), FatalIOError);
    const std::string msg = ioTest::errorOf([&] { readFieldFile(f); });
    EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

TEST(FieldFile, BinaryCountMismatchIsAnError)
{
    ioTest::ScratchDir dir;
    const fs::path f = dir.path() / "rho";
    writeScalarField(f, "0/lagrangian/fluid", std::vector<double>(10, 2.0), StreamFormat::binary);
    std::string s = ioTest::slurp(f);
    s.replace(s.find("\n10\n("), 5, "\n9\n(");  // says 9, holds 10
    ioTest::spit(f, s);
    const std::string msg = ioTest::errorOf([&] { readFieldFile(f); });
    EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("does not match"), std::string::npos) << msg;
}

TEST(FieldFile, AsciiCountMismatchIsAnError)
{
    ioTest::ScratchDir dir;
    const fs::path f = dir.path() / "p";
    writeScalarField(f, "0/lagrangian/fluid", {1, 2, 3}, StreamFormat::ascii);
    std::string s = ioTest::slurp(f);
    s.replace(s.find("\n3\n("), 4, "\n4\n(");
    ioTest::spit(f, s);
    EXPECT_THROW(readFieldFile(f), FatalIOError);
    const std::string msg = ioTest::errorOf([&] { readFieldFile(f); });
    EXPECT_NE(msg.find(f.string() + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find("count mismatch"), std::string::npos) << msg;
}

TEST(FieldFile, NonNumericAsciiNamesFileAndLine)
{
    const std::string text = headerOnly("scalarField") + "3\n(\n1\nabc\n3\n)\n";
    // header: comment line 1, FoamFile 2, { 3, 4 entries 4-7, } 8; then "3" 9, "(" 10, 1 on 11, abc on 12
    const std::string msg = ioTest::errorOf([&] { parseFieldFile(text, "some/file"); });
    EXPECT_NE(msg.find("some/file:12:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'abc'"), std::string::npos) << msg;
    EXPECT_THROW(parseFieldFile(headerOnly("labelField") + "1(1.5)", "x"), FatalIOError);
    EXPECT_THROW(parseFieldFile(headerOnly("vectorField") + "1((1 2))", "x"), FatalIOError);
}

TEST(FieldFile, BadHeaderIsAnError)
{
    EXPECT_THROW(parseFieldFile("3(1 2 3)", "x"), FatalIOError);
    EXPECT_NE(ioTest::errorOf([] { parseFieldFile("3(1 2 3)", "hdr"); }).find("hdr"), std::string::npos);
    EXPECT_THROW(parseFieldFile("FoamFile { format ascii; class scalarField; ", "x"), FatalIOError);
    EXPECT_THROW(parseFieldFile("FoamFile { format ascii; } 1(1)", "x"), FatalError);       // no class
    EXPECT_THROW(parseFieldFile("FoamFile { format text; class scalarField; } 1(1)", "x"), FatalIOError);
    const std::string msg = ioTest::errorOf([] { parseFieldFile(headerOnly("volScalarField") + "1(1)", "cls"); });
    EXPECT_NE(msg.find("volScalarField"), std::string::npos) << msg;
    EXPECT_THROW(parseFieldFile(headerOnly("scalarField") + "2(1 2) junk", "x"), FatalIOError);
}
