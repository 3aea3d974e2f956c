#include "timeFolders/TimeName.H"

#include "error/error.H"
#include "util/NumberFormat.H"

#include <algorithm>
#include <system_error>

namespace fs = std::filesystem;

namespace sphFoam
{
namespace io
{
std::string timeName(double t, int precision)
{
    if (t == 0) t = 0;  // no "-0"
    return formatGeneral(t, precision);
}

bool isTimeName(const std::string& name, double& value)
{
    if (name.empty() || name[0] == '.') return false;
    return parseDecimal(name, value);
}

std::vector<TimeDir> listTimeFolders(const fs::path& caseDir)
{
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
    {
        throw FatalError("cannot list time folders of " + caseDir.string() + ": not a directory");
    }
    std::vector<TimeDir> times;
    fs::directory_iterator it(caseDir, ec);
    if (ec)
    {
        throw FatalError("cannot list time folders of " + caseDir.string() + ": " + ec.message());
    }
    for (const fs::directory_entry& e : it)
    {
        if (!e.is_directory(ec)) continue;
        TimeDir t;
        t.name = e.path().filename().string();
        if (isTimeName(t.name, t.value)) times.push_back(t);
    }
    std::sort(times.begin(), times.end(), [](const TimeDir& a, const TimeDir& b) {
        return a.value < b.value || (a.value == b.value && a.name < b.name);
    });
    return times;
}
} // namespace io
} // namespace sphFoam
