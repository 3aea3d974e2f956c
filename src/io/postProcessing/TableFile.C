#include "postProcessing/TableFile.H"

#include "error/error.H"
#include "util/AtomicFile.H"
#include "util/NumberFormat.H"

#include <cstdlib>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace sphFoam
{
namespace io
{
fs::path postProcessingFile(const fs::path& caseDir, const std::string& function, const std::string& timeName,
                            const std::string& name)
{
    return caseDir / "postProcessing" / function / timeName / (name + ".dat");
}

namespace
{
void appendCell(std::string& s, const std::string& cell, bool first)
{
    if (!first) s += '\t';
    s += cell;
    // Pad to a common width so the file reads well; tabs still separate.
    if (cell.size() < 14) s.append(14 - cell.size(), ' ');
}

std::string headerText(const std::vector<std::string>& comments, const std::vector<std::string>& columns)
{
    std::string s;
    for (const std::string& c : comments) s += "# " + c + "\n";
    s += "# ";
    for (std::size_t i = 0; i < columns.size(); ++i) appendCell(s, columns[i], i == 0);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    s += '\n';
    return s;
}

std::string rowText(const std::vector<double>& row, int precision)
{
    std::string s;
    for (std::size_t i = 0; i < row.size(); ++i) appendCell(s, formatGeneral(row[i], precision), i == 0);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    s += '\n';
    return s;
}
} // namespace

std::string tableText(const Table& t, int precision)
{
    std::string s = headerText(t.comments, t.columns);
    for (std::size_t r = 0; r < t.rows.size(); ++r)
    {
        if (t.rows[r].size() != t.columns.size())
        {
            throw FatalError("table row " + std::to_string(r) + " has " + std::to_string(t.rows[r].size())
                             + " values for " + std::to_string(t.columns.size()) + " columns");
        }
        s += rowText(t.rows[r], precision);
    }
    return s;
}

void writeTable(const fs::path& file, const Table& t, int precision)
{
    writeFileAtomic(file, tableText(t, precision));
}

Table readTable(const fs::path& file)
{
    const std::string text = readFile(file);
    std::istringstream is(text);
    Table t;
    std::vector<std::string> hashLines;
    std::string line;
    int lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos) continue;
        if (line[first] == '#')
        {
            if (!t.rows.empty()) continue;  // comments after data: ignored
            std::string c = line.substr(first + 1);
            if (!c.empty() && c[0] == ' ') c.erase(0, 1);
            hashLines.push_back(c);
            continue;
        }
        if (t.rows.empty() && t.columns.empty())
        {
            if (!hashLines.empty())
            {
                std::istringstream cs(hashLines.back());
                std::string w;
                while (cs >> w) t.columns.push_back(w);
                hashLines.pop_back();
            }
            t.comments = hashLines;
        }
        std::istringstream ls(line);
        std::vector<double> row;
        std::string w;
        while (ls >> w)
        {
            char* end = nullptr;
            const double v = std::strtod(w.c_str(), &end);
            if (end != w.c_str() + w.size())
            {
                throw FatalIOError(file.string(), lineNo, "", "expected a number, got '" + w + "'");
            }
            row.push_back(v);
        }
        if (!t.columns.empty() && row.size() != t.columns.size())
        {
            throw FatalIOError(file.string(), lineNo, "",
                               "row has " + std::to_string(row.size()) + " values for "
                                   + std::to_string(t.columns.size()) + " columns");
        }
        t.rows.push_back(std::move(row));
    }
    if (t.rows.empty() && t.columns.empty() && !hashLines.empty())
    {
        std::istringstream cs(hashLines.back());
        std::string w;
        while (cs >> w) t.columns.push_back(w);
        hashLines.pop_back();
        t.comments = hashLines;
    }
    return t;
}

TableWriter::TableWriter(const fs::path& file, std::vector<std::string> columns,
                         const std::vector<std::string>& comments, int precision, bool append)
    : file_(file), columns_(std::move(columns)), precision_(precision)
{
    std::error_code ec;
    if (file.has_parent_path())
    {
        fs::create_directories(file.parent_path(), ec);
        if (ec) throw FatalError("cannot create directory " + file.parent_path().string() + ": " + ec.message());
    }
    const bool nonEmpty = append && fs::exists(file, ec) && fs::file_size(file, ec) > 0;
    os_.open(file, append ? std::ios::app : std::ios::trunc);
    if (!os_) throw FatalError("cannot open file " + file.string() + " for writing");
    if (!nonEmpty)
    {
        os_ << headerText(comments, columns_);
        os_.flush();
    }
    if (!os_) throw FatalError("error writing file " + file.string());
}

void TableWriter::write(const std::vector<double>& values)
{
    if (values.size() != columns_.size())
    {
        throw FatalError("table " + file_.string() + ": row has " + std::to_string(values.size())
                         + " values for " + std::to_string(columns_.size()) + " columns");
    }
    os_ << rowText(values, precision_);
    os_.flush();
    if (!os_) throw FatalError("error writing file " + file_.string());
}
} // namespace io
} // namespace sphFoam
