#include "TimeName.H"

#include "error/error.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sphFoam
{
std::string timeName(double t, TimeFormat format, int precision)
{
    if (std::abs(t) < 1e-15) t = 0;   // as OpenFOAM: no "-0" or "1e-17" folders
    std::ostringstream os;
    if (format == TimeFormat::fixed) os << std::fixed;
    else if (format == TimeFormat::scientific) os << std::scientific;
    os.precision(precision);
    os << t;
    return os.str();
}

namespace
{
bool readNumber(const std::string& s, double& v)
{
    if (s.empty()) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end && *end == '\0' && std::isfinite(v);
}
}

std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir)
{
    std::vector<TimeDirectory> times;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(caseDir, ec))
    {
        if (!e.is_directory()) continue;
        const std::string name = e.path().filename().string();
        double v;
        if (readNumber(name, v)) times.push_back({v, name});
    }
    std::sort(times.begin(), times.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
    return times;
}

std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& times, const std::string& ranges)
{
    struct Range { double lo, hi; };
    std::vector<Range> sel;
    std::stringstream ss(ranges);
    std::string item;
    while (std::getline(ss, item, ','))
    {
        const auto colon = item.find(':');
        Range r{-HUGE_VAL, HUGE_VAL};
        bool ok;
        if (colon == std::string::npos) ok = readNumber(item, r.lo), r.hi = r.lo;
        else
        {
            const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
            ok = (a.empty() || readNumber(a, r.lo)) && (b.empty() || readNumber(b, r.hi));
        }
        if (!ok || item.empty())
            throw FatalError("option -time: cannot read '" + item + "' in '" + ranges
                             + "': expected values and ranges like '0:1,5' or ':2'");
        sel.push_back(r);
    }
    std::vector<TimeDirectory> out;
    for (const auto& t : times)
    {
        const double tol = 1e-12 * std::max(1.0, std::abs(t.value));
        for (const auto& r : sel)
            if (t.value >= r.lo - tol && t.value <= r.hi + tol) { out.push_back(t); break; }
    }
    return out;
}
} // namespace sphFoam
