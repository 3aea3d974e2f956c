// postProcessing tables, OpenFOAM function-object style:
//
//   postProcessing/<function>/<startTime>/<name>.dat
//   # <comment lines>
//   # Time        depth       Umean
//   0.1           0.0512      0.873
//
// Header lines start with '#'; the last '#' line before the data names the
// columns; columns are separated by tabs (any white space is read back).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sphFoam
{
namespace io
{
//- <caseDir>/postProcessing/<function>/<timeName>/<name>.dat
std::filesystem::path postProcessingFile(const std::filesystem::path& caseDir, const std::string& function,
                                         const std::string& timeName, const std::string& name);

struct Table
{
    std::vector<std::string> comments;        //!< header lines without "# " (not the column line)
    std::vector<std::string> columns;         //!< e.g. {"Time", "depth", "Umean"}
    std::vector<std::vector<double>> rows;    //!< each columns.size() long
};

//- Text of a whole table (values with `precision` significant digits).
std::string tableText(const Table& t, int precision = 6);

//- Write a whole table atomically (folders created).
void writeTable(const std::filesystem::path& file, const Table& t, int precision = 6);

//- Read a table back. FatalIOError (file:line) on a non-numeric value or a
//  row whose length differs from the column line's.
Table readTable(const std::filesystem::path& file);

//- A table written row by row while a run goes on (flushed after each row).
class TableWriter
{
public:
    //- Creates the folders and writes the header (comments then columns);
    //  append: continue an existing file instead (no header if it is non-empty).
    TableWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                const std::vector<std::string>& comments = {}, int precision = 6, bool append = false);

    //- One row: values.size() must equal the number of columns (FatalError otherwise).
    void write(const std::vector<double>& values);

    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
    std::vector<std::string> columns_;
    int precision_;
    std::ofstream os_;
};
} // namespace io
} // namespace sphFoam
