#include "util/AtomicFile.H"

#include "error/error.H"

#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sphFoam
{
namespace io
{
fs::path temporarySibling(const fs::path& target)
{
    const fs::path name = target.filename();
    return target.parent_path() / ("." + name.string() + ".tmp-" + std::to_string(::getpid()));
}

void writeFile(const fs::path& file, const std::string& content)
{
    std::ofstream os(file, std::ios::binary | std::ios::trunc);
    if (!os) throw FatalError("cannot open file " + file.string() + " for writing");
    os.write(content.data(), std::streamsize(content.size()));
    os.close();
    if (!os) throw FatalError("error writing file " + file.string());
}

void writeFileAtomic(const fs::path& file, const std::string& content)
{
    std::error_code ec;
    if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
    const fs::path tmp = temporarySibling(file);
    try
    {
        writeFile(tmp, content);
        fs::rename(tmp, file, ec);
        if (ec)
        {
            throw FatalError("cannot rename " + tmp.string() + " to " + file.string() + ": "
                             + ec.message());
        }
    }
    catch (...)
    {
        fs::remove(tmp, ec);
        throw;
    }
}

std::string readFile(const fs::path& file)
{
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
    {
        throw FatalError("cannot open file " + file.string() + ": no such file");
    }
    std::ifstream is(file, std::ios::binary);
    if (!is) throw FatalError("cannot open file " + file.string());
    std::ostringstream ss;
    ss << is.rdbuf();
    if (is.bad()) throw FatalError("error reading file " + file.string());
    return ss.str();
}
} // namespace io
} // namespace sphFoam
