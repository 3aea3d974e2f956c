// Client test against OpenFOAM itself: every dictionary of the tutorials, of
// etc/ and of tests/data/dictionaries/valid is expanded by OpenFOAM's
// `foamDictionary -expand`; its output, read by our parser, must equal our own
// reading of the original file (keywords recursively, token streams, numbers
// to 1e-12). Our writer's output must also read back the same through
// foamDictionary. Skipped when foamDictionary is not installed.
#include "dictionary/Dictionary.H"
#include "dictionary/Tokenizer.H"
#include "dictionaryCompare.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sys/wait.h>
#include <unistd.h>

using namespace sphFoam;
namespace fs = std::filesystem;

namespace
{
std::string foamDictionaryExe()
{
    if (const char* p = std::getenv("PATH"))
    {
        std::string path(p);
        size_t start = 0;
        while (start <= path.size())
        {
            const size_t end = path.find(':', start);
            const fs::path cand = fs::path(path.substr(start, end - start)) / "foamDictionary";
            std::error_code ec;
            if (fs::is_regular_file(cand, ec) && ::access(cand.c_str(), X_OK) == 0) return cand.string();
            if (end == std::string::npos) break;
            start = end + 1;
        }
    }
    return fs::exists("/usr/bin/foamDictionary") ? "/usr/bin/foamDictionary" : "";
}

std::string shellQuote(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// stdout of `foamDictionary -precision 17 -expand file` (full precision: no
// reformatting of 0.0001612841353203498 to 0.000161284); false (and output with stderr) on failure
bool expand(const std::string& exe, const std::string& file, std::string& out)
{
    const std::string cmd = "WM_PROJECT_DIR=/usr/share/openfoam " + shellQuote(exe) + " -precision 17 -expand " +
                            shellQuote(file) + " 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return false;
    out.clear();
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int status = ::pclose(p);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

bool startsWithFoamFile(const fs::path& f)
{
    std::error_code ec;
    if (!fs::is_regular_file(f, ec) || fs::file_size(f, ec) > (8u << 20)) return false;
    std::ifstream in(f, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::vector<Token> t = tokenize(text, f.string()).tokens;
    if (t.size() < 2 || t[0].kind != Token::Kind::word || t[0].text != "FoamFile" || !t[1].isPunct('{'))
        return false;
    // a dictionary, not a field/list file: after the header comes a keyword (or nothing)
    size_t k = 2;
    for (int depth = 1; k < t.size() && depth > 0; ++k)
        depth += t[k].isPunct('{') ? 1 : (t[k].isPunct('}') ? -1 : 0);
    return k >= t.size() || t[k].kind == Token::Kind::word || t[k].kind == Token::Kind::string;
}

std::vector<std::string> dictionaryFiles()
{
    std::vector<std::string> files;
    const fs::path src(SPHFOAM_SOURCE_DIR);
    for (const fs::path dir : {src / "tutorials", src / "etc", fs::path(SPHFOAM_TEST_DATA) / "dictionaries/valid"})
    {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) continue;
        for (fs::recursive_directory_iterator it(dir, ec), end; it != end; it.increment(ec))
        {
            if (ec) break;
            if (startsWithFoamFile(it->path())) files.push_back(it->path().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}
} // namespace

TEST(FoamDictionaryClient, FindsTheSampleDictionaries)
{
    const auto files = dictionaryFiles();
    int samples = 0;
    for (const auto& f : files) samples += f.find("/dictionaries/valid/") != std::string::npos;
    EXPECT_GE(samples, 4);
    RecordProperty("dictionaries", int(files.size()));
    std::cout << "checking " << files.size() << " dictionaries:\n";
    for (const auto& f : files) std::cout << "  " << f << "\n";
}

TEST(FoamDictionaryClient, ExpandedByFoamDictionaryReadsTheSame)
{
    const std::string exe = foamDictionaryExe();
    if (exe.empty()) GTEST_SKIP() << "foamDictionary (OpenFOAM) is not installed";
    for (const std::string& f : dictionaryFiles())
    {
        SCOPED_TRACE(f);
        std::string out;
        ASSERT_TRUE(expand(exe, f, out)) << out;
        const Dictionary ours = Dictionary::read(f);
        const Dictionary theirs = Dictionary::parse(out, f + " (foamDictionary -expand)");
        EXPECT_EQ(sphFoamTest::compareDicts(ours, theirs, 1e-12), "") << "foamDictionary output:\n" << out;
    }
}

TEST(FoamDictionaryClient, WrittenBackReadsTheSameInFoamDictionary)
{
    const std::string exe = foamDictionaryExe();
    if (exe.empty()) GTEST_SKIP() << "foamDictionary (OpenFOAM) is not installed";
    const fs::path tmp = fs::temp_directory_path() / ("sphFoamDictWrite." + std::to_string(::getpid()));
    fs::create_directories(tmp);
    int k = 0;
    for (const std::string& f : dictionaryFiles())
    {
        SCOPED_TRACE(f);
        const Dictionary ours = Dictionary::read(f);
        const fs::path written = tmp / ("dict" + std::to_string(k++));
        {
            std::ofstream os(written);
            ours.write(os);
        }
        std::string out;
        ASSERT_TRUE(expand(exe, written.string(), out)) << out;
        const Dictionary theirs = Dictionary::parse(out, written.string());
        EXPECT_EQ(sphFoamTest::compareDicts(ours, theirs, 1e-12), "") << ours.toString() << "\n---\n" << out;
    }
    std::error_code ec;
    fs::remove_all(tmp, ec);
}
