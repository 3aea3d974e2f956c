#include "fields/FoamHeader.H"

#include "dictionary/Dictionary.H"
#include "error/error.H"

#include <algorithm>

namespace sphFoam
{
namespace io
{
const char* formatName(StreamFormat f)
{
    return f == StreamFormat::binary ? "binary" : "ascii";
}

StreamFormat parseFormat(const std::string& name)
{
    if (name == "ascii") return StreamFormat::ascii;
    if (name == "binary") return StreamFormat::binary;
    throw FatalError("unknown stream format '" + name + "': expected ascii or binary");
}

const char* foamFileEnd()
{
    return "// ************************************************************************* //\n";
}

std::string foamHeaderText(const FoamHeader& h)
{
    auto line = [](const char* key, const std::string& value) {
        std::string s = "    ";
        s += key;
        s.append(12 - std::min<std::size_t>(11, std::char_traits<char>::length(key)), ' ');
        s += value;
        s += ";\n";
        return s;
    };
    std::string s =
        "/*--------------------------------*- C++ -*----------------------------------*\\\n"
        "| sphFoam: weakly compressible SPH for open-channel flow                      |\n"
        "\\*---------------------------------------------------------------------------*/\n"
        "FoamFile\n{\n";
    s += line("version", h.version);
    s += line("format", formatName(h.format));
    if (h.format == StreamFormat::binary)
    {
        s += line("arch", "\"" + (h.arch.empty() ? std::string(binaryArch()) : h.arch) + "\"");
    }
    s += line("class", h.className);
    if (!h.location.empty()) s += line("location", "\"" + h.location + "\"");
    s += line("object", h.object);
    s += "}\n";
    s += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return s;
}

int lineOf(const std::string& text, std::size_t pos)
{
    pos = std::min(pos, text.size());
    return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(pos), '\n'));
}

std::size_t skipSpaceAndComments(const std::string& t, std::size_t pos)
{
    while (pos < t.size())
    {
        const char c = t[pos];
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v')
        {
            ++pos;
        }
        else if (c == '/' && pos + 1 < t.size() && t[pos + 1] == '/')
        {
            pos = t.find('\n', pos);
            if (pos == std::string::npos) return t.size();
        }
        else if (c == '/' && pos + 1 < t.size() && t[pos + 1] == '*')
        {
            const std::size_t e = t.find("*/", pos + 2);
            if (e == std::string::npos) return t.size();
            pos = e + 2;
        }
        else
        {
            break;
        }
    }
    return pos;
}

namespace
{
std::size_t skipSpace(const std::string& t, std::size_t pos)
{
    return skipSpaceAndComments(t, pos);
}

std::string entryText(const Dictionary& d, const std::string& key, const std::string& file,
                      bool required)
{
    const Entry* e = d.findEntry(key);
    if (!e)
    {
        if (!required) return std::string();
        throw FatalIOError(file, d.line(), key, "is required in the FoamFile header but missing");
    }
    if (e->isDict() || e->tokens().size() != 1)
    {
        throw FatalIOError(file, e->line(), key, "expects a single word or string in the FoamFile header");
    }
    return e->tokens()[0].text;
}

//- Where the FoamFile { ... } block that starts at start ends (one past its
//  '}'; strings skipped).
std::size_t headerBlockEnd(const std::string& text, std::size_t start, const std::string& fileName)
{
    const std::string key = "FoamFile";
    if (text.compare(start, key.size(), key) != 0)
    {
        throw FatalIOError(fileName, lineOf(text, start), "",
                           "bad header: expected 'FoamFile { ... }' at the start of the file");
    }
    std::size_t pos = skipSpace(text, start + key.size());
    if (pos >= text.size() || text[pos] != '{')
    {
        throw FatalIOError(fileName, lineOf(text, pos), "FoamFile", "bad header: expected '{'");
    }
    int depth = 0;
    while (pos < text.size())
    {
        pos = skipSpace(text, pos);
        if (pos >= text.size()) break;
        const char c = text[pos];
        if (c == '"')
        {
            ++pos;
            while (pos < text.size() && text[pos] != '"' && text[pos] != '\n')
            {
                if (text[pos] == '\\') ++pos;
                ++pos;
            }
            ++pos;
            continue;
        }
        if (c == '{') ++depth;
        if (c == '}' && --depth == 0) return pos + 1;
        ++pos;
    }
    throw FatalIOError(fileName, lineOf(text, start), "FoamFile", "bad header: no closing '}' for the FoamFile header");
}

//- The binary layout of arch "LSB;label=32;scalar=64" (big-endian refused).
void readArch(FoamHeader& h, const Dictionary& d, const std::string& fileName)
{
    const int archLine = d.lookupEntry("arch").line();
    if (h.arch.find("MSB") != std::string::npos)
    {
        throw FatalIOError(fileName, archLine, "arch",
                           "big-endian (MSB) binary data is not supported, got '" + h.arch + "'");
    }
    auto bits = [&](const std::string& what, int deflt) {
        const std::size_t p = h.arch.find(what + "=");
        if (p == std::string::npos) return deflt;
        const int b = std::atoi(h.arch.c_str() + p + what.size() + 1);
        if (b != 32 && b != 64)
        {
            throw FatalIOError(fileName, archLine, "arch",
                               "expects " + what + "=32 or " + what + "=64, got '" + h.arch + "'");
        }
        return b;
    };
    h.labelBytes = bits("label", 32) / 8;
    h.scalarBytes = bits("scalar", 64) / 8;
}
} // namespace

FoamHeader readFoamHeader(const std::string& text, const std::string& fileName)
{
    const std::size_t start = skipSpace(text, 0);
    const std::size_t end = headerBlockEnd(text, start, fileName);

    // Keep line numbers of the file: pad with the newlines before the header.
    const int startLine = lineOf(text, start);
    std::string headerText(std::size_t(startLine - 1), '\n');
    headerText.append(text, start, end - start);

    const Dictionary dict = Dictionary::parse(headerText, fileName);
    if (!dict.isDict("FoamFile"))
    {
        throw FatalIOError(fileName, startLine, "FoamFile", "bad header: expected a dictionary");
    }
    const Dictionary& d = dict.subDict("FoamFile");

    FoamHeader h;
    h.version = entryText(d, "version", fileName, false);
    const std::string fmt = entryText(d, "format", fileName, true);
    if (fmt == "ascii") h.format = StreamFormat::ascii;
    else if (fmt == "binary") h.format = StreamFormat::binary;
    else
    {
        throw FatalIOError(fileName, d.lookupEntry("format").line(), "format",
                           "expects ascii or binary, got '" + fmt + "'");
    }
    h.className = entryText(d, "class", fileName, true);
    h.location = entryText(d, "location", fileName, false);
    h.object = entryText(d, "object", fileName, false);
    h.arch = entryText(d, "arch", fileName, false);
    if (h.format == StreamFormat::binary && !h.arch.empty()) readArch(h, d, fileName);

    h.bodyStart = end;
    h.bodyLine = lineOf(text, end);
    return h;
}
} // namespace io
} // namespace sphFoam
