#include "error.H"

namespace sphFoam
{
std::string formatIOError(const std::string& file, int line, const std::string& keyword, const std::string& what)
{
    std::string s;
    if (!file.empty())
    {
        s += file;
        if (line > 0) s += ":" + std::to_string(line);
        s += ": ";
    }
    if (!keyword.empty()) s += "keyword '" + keyword + "' ";
    s += what;
    return s;
}

FatalIOError::FatalIOError(const std::string& file, int line, const std::string& keyword, const std::string& what)
    : FatalError(formatIOError(file, line, keyword, what)), file_(file), line_(line), keyword_(keyword)
{}
} // namespace sphFoam
