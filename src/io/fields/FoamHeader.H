// The FoamFile header of OpenFOAM data files: writing it, and cutting it out
// of a file's text and reading it with the dictionary parser.
#pragma once

#include <cstddef>
#include <string>

namespace sphFoam
{
namespace io
{
enum class StreamFormat
{
    ascii,
    binary
};

//- "ascii" / "binary"
const char* formatName(StreamFormat f);
//- Inverse of formatName; FatalError listing the valid names otherwise.
StreamFormat parseFormat(const std::string& name);

//- Architecture tag written (and expected) in binary files.
inline const char* binaryArch() { return "LSB;label=32;scalar=64"; }

struct FoamHeader
{
    std::string version = "2.0";
    StreamFormat format = StreamFormat::ascii;
    std::string arch;        //!< binary only: "LSB;label=32;scalar=64"
    std::string className;   //!< e.g. scalarField, dictionary
    std::string location;    //!< e.g. 0.5/lagrangian/fluid (without quotes)
    std::string object;      //!< file name

    // Set by readFoamHeader
    std::size_t bodyStart = 0;  //!< offset of the first character after '}'
    int bodyLine = 1;           //!< line of that character
    int labelBytes = 4;         //!< from arch (binary)
    int scalarBytes = 8;        //!< from arch (binary)
};

//- Banner comment, FoamFile { ... } and the separator line, ready for data.
//  arch is written for binary files only.
std::string foamHeaderText(const FoamHeader& h);

//- Text of the separator comment that OpenFOAM writes at the end of files.
const char* foamFileEnd();

//- Find the FoamFile header at the start of text (after comments) and parse it.
//  fileName is used in messages ("file:line: ..."). Throws FatalIOError when the
//  header is missing or malformed, or format/arch are not understood.
FoamHeader readFoamHeader(const std::string& text, const std::string& fileName);

//- Skip white space and C/C++ comments from pos; returns the new position.
std::size_t skipSpaceAndComments(const std::string& text, std::size_t pos);

//- Line number (1-based) of offset pos in text.
int lineOf(const std::string& text, std::size_t pos);
} // namespace io
} // namespace sphFoam
