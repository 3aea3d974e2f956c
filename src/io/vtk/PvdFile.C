#include "vtk/PvdFile.H"

#include "error/error.H"
#include "fields/FoamHeader.H"
#include "util/AtomicFile.H"
#include "util/NumberFormat.H"

#include <cctype>
#include <cstdlib>
#include <map>

namespace sphFoam
{
namespace io
{
namespace
{
std::string xmlEscape(const std::string& s)
{
    std::string o;
    for (char c : s)
    {
        switch (c)
        {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            case '\'': o += "&apos;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string xmlUnescape(const std::string& s)
{
    static const std::pair<const char*, char> ents[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string o;
    for (std::size_t i = 0; i < s.size();)
    {
        bool done = false;
        if (s[i] == '&')
        {
            for (const auto& e : ents)
            {
                const std::string k = e.first;
                if (s.compare(i, k.size(), k) == 0)
                {
                    o += e.second;
                    i += k.size();
                    done = true;
                    break;
                }
            }
        }
        if (!done) o += s[i++];
    }
    return o;
}

// Attributes name="value" of one tag's text (between '<name' and '>').
std::map<std::string, std::string> attributes(const std::string& tag)
{
    std::map<std::string, std::string> a;
    std::size_t i = 0;
    while (i < tag.size())
    {
        while (i < tag.size() && !(std::isalpha(static_cast<unsigned char>(tag[i])) || tag[i] == '_')) ++i;
        const std::size_t k0 = i;
        while (i < tag.size() && (std::isalnum(static_cast<unsigned char>(tag[i])) || tag[i] == '_' || tag[i] == '-'))
            ++i;
        const std::string key = tag.substr(k0, i - k0);
        while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
        if (i >= tag.size() || tag[i] != '=') continue;
        ++i;
        while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
        if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
        const char q = tag[i++];
        const std::size_t v0 = i;
        while (i < tag.size() && tag[i] != q) ++i;
        a[key] = xmlUnescape(tag.substr(v0, i - v0));
        ++i;
    }
    return a;
}
} // namespace

std::string pvdText(const std::vector<PvdEntry>& entries)
{
    std::string s = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
    for (const PvdEntry& e : entries)
    {
        s += "    <DataSet timestep=\"" + formatShortest(e.time) + "\" group=\"\" part=\"" + std::to_string(e.part)
           + "\" file=\"" + xmlEscape(e.file) + "\"/>\n";
    }
    s += "  </Collection>\n</VTKFile>\n";
    return s;
}

void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries)
{
    writeFileAtomic(file, pvdText(entries));
}

std::vector<PvdEntry> parsePvd(const std::string& text, const std::string& fileName)
{
    auto fail = [&](std::size_t pos, const std::string& what) -> void {
        throw FatalIOError(fileName, lineOf(text, pos), "", what);
    };
    const std::size_t root = text.find("<VTKFile");
    if (root == std::string::npos) fail(0, "not a VTK collection file: no <VTKFile> element");
    {
        const std::size_t e = text.find('>', root);
        if (e == std::string::npos) fail(root, "truncated <VTKFile> element");
        const auto a = attributes(text.substr(root + 8, e - root - 8));
        const auto t = a.find("type");
        if (t == a.end() || t->second != "Collection")
        {
            fail(root, "not a VTK collection file: <VTKFile> type is not \"Collection\"");
        }
    }
    const std::size_t coll = text.find("<Collection", root);
    if (coll == std::string::npos) fail(root, "no <Collection> element");
    const std::size_t collTagEnd = text.find('>', coll);
    if (collTagEnd == std::string::npos) fail(coll, "truncated <Collection> element");
    const bool emptyCollection = text[collTagEnd - 1] == '/';  // <Collection/>
    const std::size_t collEnd = emptyCollection ? collTagEnd : text.find("</Collection>", coll);
    if (collEnd == std::string::npos || text.find("</VTKFile>", collEnd) == std::string::npos)
    {
        fail(text.size(), "truncated collection file: missing </Collection> or </VTKFile>");
    }

    std::vector<PvdEntry> entries;
    std::size_t pos = coll;
    while ((pos = text.find("<DataSet", pos)) != std::string::npos && pos < collEnd)
    {
        const std::size_t e = text.find('>', pos);
        if (e == std::string::npos) fail(pos, "truncated <DataSet> element");
        const auto a = attributes(text.substr(pos + 8, e - pos - 8));
        const auto t = a.find("timestep");
        const auto f = a.find("file");
        if (t == a.end() || f == a.end() || f->second.empty())
        {
            fail(pos, "<DataSet> needs timestep and file attributes");
        }
        PvdEntry entry;
        char* end = nullptr;
        entry.time = std::strtod(t->second.c_str(), &end);
        if (t->second.empty() || end != t->second.c_str() + t->second.size())
        {
            fail(pos, "<DataSet> timestep expects a number, got '" + t->second + "'");
        }
        entry.file = f->second;
        if (const auto p = a.find("part"); p != a.end())
        {
            const long part = std::strtol(p->second.c_str(), &end, 10);
            if (p->second.empty() || end != p->second.c_str() + p->second.size() || part < 0)
                fail(pos, "<DataSet> part expects a non-negative integer, got '" + p->second + "'");
            entry.part = int(part);
        }
        entries.push_back(entry);
        pos = e;
    }
    return entries;
}

std::vector<PvdEntry> readPvd(const std::filesystem::path& file)
{
    return parsePvd(readFile(file), file.string());
}
} // namespace io
} // namespace sphFoam
