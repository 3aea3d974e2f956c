// Whole-file reading and atomic file writing (temporary sibling + rename), so a
// reader (ParaView, a restart) never sees a half-written file.
#pragma once

#include <filesystem>
#include <string>

namespace sphFoam
{
namespace io
{
//- Hidden temporary sibling of target: <dir>/.<name>.tmp-<pid>
std::filesystem::path temporarySibling(const std::filesystem::path& target);

//- Write content to file.tmp then rename over file. Parent folders are created.
//  Throws FatalError (naming the file) on failure and leaves no temporary behind.
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);

//- Write content to file (not atomic; for files inside a temporary folder).
void writeFile(const std::filesystem::path& file, const std::string& content);

//- Whole file as bytes. Throws FatalError "cannot open file <file>" when missing.
std::string readFile(const std::filesystem::path& file);
} // namespace io
} // namespace sphFoam
