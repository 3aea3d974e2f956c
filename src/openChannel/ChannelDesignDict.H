// Dictionary front end of the design: system/channelDesignDict in, the printed
// table and the system/channelDesign dictionary out (keywords H, dx, Crough, ...
// that other case dictionaries #include and use as $H, $dx, $Crough).
#pragma once

#include "ChannelDesign.H"

#include "dictionary/Dictionary.H"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sphFoam
{
namespace openChannel
{
//- The keywords system/channelDesignDict may hold.
const std::vector<std::string>& designDictKeywords();

//- Inputs from the dictionary (FatalIOError at file:line for a bad value).
//  calibrationFile, when given, is relative to caseDir.
DesignInputs readDesignInputs(const Dictionary& dict, const std::filesystem::path& caseDir);

//- readDesignInputs + designChannel; a DesignError becomes a FatalIOError at the
//  keyword's file:line. Unknown keywords are added to the warnings.
ChannelDesign designFromDictionary(const Dictionary& dict, const std::filesystem::path& caseDir);

//- Readable table of inputs and design, then the warnings as "Warning: ..." lines.
void printDesign(std::ostream& os, const ChannelDesign& d);

//- Text of system/channelDesign: FoamFile header (class dictionary, object
//  channelDesign), every value with a trailing comment of its units.
std::string designDictText(const ChannelDesign& d);
} // namespace openChannel
} // namespace sphFoam
