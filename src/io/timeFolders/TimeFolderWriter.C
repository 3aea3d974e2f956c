#include "timeFolders/TimeFolderWriter.H"

#include "error/error.H"
#include "fields/FieldFile.H"
#include "util/AtomicFile.H"
#include "util/NumberFormat.H"

#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sphFoam
{
namespace io
{
namespace detail
{
std::function<void(const fs::path&)> beforeFileWrite;
}

namespace
{
void hook(const fs::path& file)
{
    if (detail::beforeFileWrite) detail::beforeFileWrite(file);
}

std::string entry(const char* key, const std::string& value)
{
    std::string s = key;
    s.append(s.size() < 16 ? 16 - s.size() : 1, ' ');
    return s + value + ";\n";
}

void checkName(const std::string& name, const char* what)
{
    if (name.empty() || name == "." || name == ".." || name[0] == '.'
        || name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
    {
        throw FatalError(std::string("invalid ") + what + " name '" + name + "'");
    }
}

void makeDirs(const fs::path& dir)
{
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw FatalError("cannot create directory " + dir.string() + ": " + ec.message());
}
} // namespace

std::string uniformTimeText(const std::string& timeName, const TimeInfo& time)
{
    FoamHeader h;
    h.className = "dictionary";
    h.location = timeName + "/uniform";
    h.object = "time";
    std::string s = foamHeaderText(h);
    s += entry("value", formatShortest(time.value));
    s += entry("name", "\"" + timeName + "\"");
    s += entry("index", std::to_string(time.index));
    s += entry("deltaT", formatShortest(time.deltaT));
    s += entry("deltaT0", formatShortest(time.deltaT0 < 0 ? time.deltaT : time.deltaT0));
    s += "\n\n";
    s += foamFileEnd();
    return s;
}

void writeCloudFiles(const fs::path& dir, const std::string& location, const FieldSet& fields,
                     StreamFormat format, int precision)
{
    const fs::path pos = dir / "positions";
    hook(pos);
    writeVectorField(pos, location, fields.positions, format, precision);
    for (const auto& f : fields.scalars)
    {
        hook(dir / f.first);
        writeScalarField(dir / f.first, location, f.second, format, precision);
    }
    for (const auto& f : fields.vectors)
    {
        hook(dir / f.first);
        writeVectorField(dir / f.first, location, f.second, format, precision);
    }
    for (const auto& f : fields.labels)
    {
        hook(dir / f.first);
        writeLabelField(dir / f.first, location, f.second, format);
    }
}

fs::path writeTimeFolder(const fs::path& caseDir, const std::string& timeName, const TimeInfo& time,
                         const CloudMap& clouds, StreamFormat format, int precision)
{
    checkName(timeName, "time folder");
    for (const auto& c : clouds)
    {
        checkName(c.first, "cloud");
        c.second.check("cloud '" + c.first + "' of time " + timeName);
    }
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
    {
        throw FatalError("cannot write time " + timeName + ": case directory " + caseDir.string()
                         + " does not exist");
    }

    const std::string pid = std::to_string(::getpid());
    const fs::path final = caseDir / timeName;
    const fs::path tmp = caseDir / ("." + timeName + ".tmp-" + pid);
    const fs::path aside = caseDir / ("." + timeName + ".old-" + pid);

    fs::remove_all(tmp, ec);
    try
    {
        makeDirs(tmp / "uniform");
        const fs::path timeFile = tmp / "uniform" / "time";
        hook(timeFile);
        writeFile(timeFile, uniformTimeText(timeName, time));

        for (const auto& c : clouds)
        {
            const fs::path dir = tmp / "lagrangian" / c.first;
            makeDirs(dir);
            writeCloudFiles(dir, timeName + "/lagrangian/" + c.first, c.second, format, precision);
        }

        // Swap in: old aside, new in place, old removed.
        bool hadOld = false;
        if (fs::exists(fs::symlink_status(final, ec)))
        {
            fs::remove_all(aside, ec);
            fs::rename(final, aside, ec);
            if (ec)
            {
                throw FatalError("cannot replace " + final.string() + ": " + ec.message());
            }
            hadOld = true;
        }
        fs::rename(tmp, final, ec);
        if (ec)
        {
            const std::string msg = ec.message();
            if (hadOld) fs::rename(aside, final, ec);
            throw FatalError("cannot rename " + tmp.string() + " to " + final.string() + ": " + msg);
        }
        if (hadOld) fs::remove_all(aside, ec);
    }
    catch (...)
    {
        fs::remove_all(tmp, ec);
        throw;
    }
    return final;
}
} // namespace io
} // namespace sphFoam
