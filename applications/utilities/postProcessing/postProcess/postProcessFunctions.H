// The functions of postProcess (-func NAME), one file each, and what they share.
#pragma once

#include "Time/TimeName.H"
#include "argList/ArgList.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphFoam
{
namespace postProcessFunctions
{
//- The time folders chosen by -time / -latestTime (all when neither is given);
//  FatalError when none is left.
std::vector<TimeDirectory> selectedTimes(const ArgList& args, const std::filesystem::path& caseDir);

int openChannel(const ArgList& args);
int damBreakFront(const ArgList& args);
int hydrostaticPressure(const ArgList& args);
} // namespace postProcessFunctions
} // namespace sphFoam
