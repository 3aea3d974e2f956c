// Reading a time folder back: clouds of field files, and uniform/time.
#pragma once

#include "fields/FieldSet.H"
#include "timeFolders/TimeFolderWriter.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphFoam
{
namespace io
{
//- Every field file in <caseDir>/<timeName>/lagrangian/<cloud>/ (hidden files
//  and backups ending in '~' skipped). positions is required and must be a
//  vectorField; every field must have positions.size() values. FatalError /
//  FatalIOError naming the folder or file otherwise.
FieldSet readCloud(const std::filesystem::path& caseDir, const std::string& timeName,
                   const std::string& cloudName);

//- Same, from a cloud folder.
FieldSet readCloudDir(const std::filesystem::path& cloudDir);

//- Names of the clouds in <caseDir>/<timeName>/lagrangian (sorted; none: empty).
std::vector<std::string> listClouds(const std::filesystem::path& caseDir, const std::string& timeName);

//- <caseDir>/<timeName>/uniform/time. FatalError when missing or malformed.
TimeInfo readTimeInfo(const std::filesystem::path& caseDir, const std::string& timeName);
} // namespace io
} // namespace sphFoam
