// Shared helpers of the io tests: a scratch folder per test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace ioTest
{
//- A fresh, empty folder under the system temp dir, removed at the end.
class ScratchDir
{
public:
    ScratchDir()
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = "sphFoamIO-";
        if (info) name += std::string(info->test_suite_name()) + "-" + info->name();
        name += "-" + std::to_string(::getpid());
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline std::string slurp(const std::filesystem::path& f)
{
    std::ifstream is(f, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

inline void spit(const std::filesystem::path& f, const std::string& s)
{
    std::ofstream os(f, std::ios::binary | std::ios::trunc);
    os << s;
}

//- Names in dir starting with '.' (temporaries).
inline int hiddenEntries(const std::filesystem::path& dir)
{
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
    {
        if (e.path().filename().string()[0] == '.') ++n;
    }
    return n;
}

//- Message of the FatalError thrown by f ("" when none).
template<class F>
std::string errorOf(F&& f)
{
    try
    {
        f();
    }
    catch (const std::exception& e)
    {
        return e.what();
    }
    return "";
}
} // namespace ioTest
