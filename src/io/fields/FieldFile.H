// OpenFOAM field files of a particle cloud: <time>/lagrangian/<cloud>/<field>.
//
//   FoamFile { version 2.0; format ascii|binary; [arch "LSB;label=32;scalar=64";]
//              class scalarField|vectorField|labelField;
//              location "<time>/lagrangian/<cloud>"; object <field>; }
//   ascii:  N ( one value per line )          vectors as (x y z)
//   binary: N ( raw little-endian bytes )     N = 0: just "0", as OpenFOAM writes
//
// Ascii scalars are written with `precision` significant digits (general
// format); binary round-trips exactly. The reader also takes OpenFOAM's other
// list spellings: "N(a b c)" on one line, uniform "N{v}", a list without count,
// and binary files with label=64 or scalar=32.
#pragma once

#include "fields/FoamHeader.H"
#include "primitives/Vec3.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphFoam
{
namespace io
{
enum class FieldKind
{
    scalar,
    vector,
    label
};

//- scalarField, vectorField, labelField
const char* fieldClassName(FieldKind k);

//- A field file's contents: the header and the values of its kind.
struct FieldData
{
    FoamHeader header;
    FieldKind kind = FieldKind::scalar;
    std::vector<double> scalars;
    std::vector<dvec> vectors;
    std::vector<int> labels;

    std::size_t size() const;
};

// Writing: file's name is the object name; location goes in the header.
// Throws FatalError naming the file when it cannot be written.
void writeScalarField(const std::filesystem::path& file, const std::string& location,
                      const std::vector<double>& values, StreamFormat format, int precision = 6);
void writeVectorField(const std::filesystem::path& file, const std::string& location,
                      const std::vector<dvec>& values, StreamFormat format, int precision = 6);
void writeLabelField(const std::filesystem::path& file, const std::string& location,
                     const std::vector<int>& values, StreamFormat format);

//- File contents (header and list) without writing, as the writers above write them.
std::string scalarFieldText(const std::string& object, const std::string& location,
                            const std::vector<double>& values, StreamFormat format, int precision = 6);
std::string vectorFieldText(const std::string& object, const std::string& location,
                            const std::vector<dvec>& values, StreamFormat format, int precision = 6);
std::string labelFieldText(const std::string& object, const std::string& location,
                           const std::vector<int>& values, StreamFormat format);

//- Read a field file; format and kind come from the header. Errors
//  (FatalError / FatalIOError with file:line): missing file, bad header,
//  unsupported class, count mismatch, truncated binary data, non-numeric values.
FieldData readFieldFile(const std::filesystem::path& file);

//- Same, from text already in memory (fileName for messages).
FieldData parseFieldFile(const std::string& text, const std::string& fileName);
} // namespace io
} // namespace sphFoam
