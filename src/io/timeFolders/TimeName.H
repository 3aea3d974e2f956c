// Time folder names: formatting a time as OpenFOAM names its folders, and
// listing a case's time folders as foamListTimes does.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sphFoam
{
namespace io
{
//- Folder name of time t: general format with `precision` significant digits
//  (OpenFOAM's timeName): 0 -> "0", 0.5 -> "0.5", 2e-05 -> "2e-05".
std::string timeName(double t, int precision = 6);

//- Does name spell a time (a finite decimal number, not hidden)? Sets value.
bool isTimeName(const std::string& name, double& value);

struct TimeDir
{
    std::string name;  //!< folder name as on disk
    double value = 0;  //!< its numeric value
};

//- Sub-folders of caseDir whose names are numbers, sorted by value (ties by
//  name). constant, system, VTK, postProcessing, hidden temporaries are left out.
//  An unreadable or missing caseDir gives FatalError.
std::vector<TimeDir> listTimeFolders(const std::filesystem::path& caseDir);
} // namespace io
} // namespace sphFoam
