// Writing a time folder of a case, atomically:
//
//   <case>/<time>/uniform/time                    value, name, index, deltaT, deltaT0
//   <case>/<time>/lagrangian/<cloud>/positions     vectorField
//   <case>/<time>/lagrangian/<cloud>/<field>       scalarField | vectorField | labelField
//
// Everything is written into a hidden sibling <case>/.<time>.tmp-<pid>, which is
// then renamed to <case>/<time>. An existing <case>/<time> is first renamed
// aside (.<time>.old-<pid>) and removed after the new folder is in place, so at
// every moment either the complete old or the complete new folder exists. When
// anything fails, the temporary folder is removed, the old folder (if any) is
// left as it was, and the error is rethrown.
#pragma once

#include "fields/FieldSet.H"
#include "fields/FoamHeader.H"

#include <filesystem>
#include <functional>
#include <map>
#include <string>

namespace sphFoam
{
namespace io
{
//- Contents of <time>/uniform/time.
struct TimeInfo
{
    double value = 0;     //!< time
    long index = 0;       //!< time-step index
    double deltaT = 0;    //!< current time step
    double deltaT0 = -1;  //!< previous time step; negative: same as deltaT
};

//- Clouds by name, e.g. {"fluid", ...}, {"boundary", ...}.
using CloudMap = std::map<std::string, FieldSet>;

//- Write <caseDir>/<timeName> atomically (see above); returns its path.
//  Each FieldSet is checked first (sizes, names): FatalError before anything
//  is written. precision: significant digits of ascii scalars.
std::filesystem::path writeTimeFolder(const std::filesystem::path& caseDir, const std::string& timeName,
                                      const TimeInfo& time, const CloudMap& clouds,
                                      StreamFormat format = StreamFormat::ascii, int precision = 6);

//- Text of <time>/uniform/time (ascii dictionary; times written exactly).
std::string uniformTimeText(const std::string& timeName, const TimeInfo& time);

//- Write one cloud's field files into an existing folder dir (not atomic:
//  used inside the temporary folder). location goes in the headers.
void writeCloudFiles(const std::filesystem::path& dir, const std::string& location,
                     const FieldSet& fields, StreamFormat format, int precision);

namespace detail
{
//- Test hook: when set, called with every file path before the file is
//  written inside the temporary folder; throwing from it simulates a failure.
extern std::function<void(const std::filesystem::path&)> beforeFileWrite;
} // namespace detail
} // namespace io
} // namespace sphFoam
