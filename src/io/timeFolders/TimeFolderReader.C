#include "timeFolders/TimeFolderReader.H"

#include "dictionary/Dictionary.H"
#include "error/error.H"
#include "fields/FieldFile.H"

#include <algorithm>
#include <system_error>

namespace fs = std::filesystem;

namespace sphFoam
{
namespace io
{
FieldSet readCloudDir(const fs::path& dir)
{
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
    {
        throw FatalError("cannot read cloud " + dir.string() + ": no such directory");
    }
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    {
        const std::string name = e.path().filename().string();
        if (name.empty() || name[0] == '.' || name.back() == '~') continue;
        if (!e.is_regular_file(ec)) continue;
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());

    const fs::path posFile = dir / "positions";
    if (std::find(files.begin(), files.end(), posFile) == files.end())
    {
        throw FatalError("cannot open file " + posFile.string() + ": cloud has no positions");
    }

    FieldSet cloud;
    FieldData pos = readFieldFile(posFile);
    if (pos.kind != FieldKind::vector)
    {
        throw FatalIOError(posFile.string(), 0, "class",
                           "expects vectorField for positions, got '" + pos.header.className + "'");
    }
    cloud.positions = std::move(pos.vectors);

    for (const fs::path& f : files)
    {
        if (f == posFile) continue;
        FieldData d = readFieldFile(f);
        if (d.size() != cloud.size())
        {
            throw FatalIOError(f.string(), 0, "",
                               "count mismatch: " + std::to_string(d.size()) + " values, but the cloud has "
                                   + std::to_string(cloud.size()) + " positions");
        }
        const std::string name = f.filename().string();
        switch (d.kind)
        {
            case FieldKind::scalar: cloud.scalars[name] = std::move(d.scalars); break;
            case FieldKind::vector: cloud.vectors[name] = std::move(d.vectors); break;
            case FieldKind::label: cloud.labels[name] = std::move(d.labels); break;
        }
    }
    return cloud;
}

FieldSet readCloud(const fs::path& caseDir, const std::string& timeName, const std::string& cloudName)
{
    return readCloudDir(caseDir / timeName / "lagrangian" / cloudName);
}

std::vector<std::string> listClouds(const fs::path& caseDir, const std::string& timeName)
{
    std::vector<std::string> names;
    const fs::path dir = caseDir / timeName / "lagrangian";
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    {
        const std::string name = e.path().filename().string();
        if (!name.empty() && name[0] != '.' && e.is_directory(ec)) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

TimeInfo readTimeInfo(const fs::path& caseDir, const std::string& timeName)
{
    const fs::path file = caseDir / timeName / "uniform" / "time";
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
    {
        throw FatalError("cannot open file " + file.string() + ": no such file");
    }
    const Dictionary d = Dictionary::read(file);
    TimeInfo t;
    t.value = d.get<double>("value");
    t.index = d.get<long>("index");
    t.deltaT = d.get<double>("deltaT");
    t.deltaT0 = d.getOrDefault<double>("deltaT0", t.deltaT);
    return t;
}
} // namespace io
} // namespace sphFoam
