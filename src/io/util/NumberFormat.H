// Number <-> text as OpenFOAM writes and reads it.
#pragma once

#include <string>

namespace sphFoam
{
namespace io
{
//- General format with `precision` significant digits, as a std::ostream
//  with setprecision(precision) writes a double (printf "%.*g"):
//  0.5 -> "0.5", 1e-05 -> "1e-05", 100 -> "100", -0.0 -> "-0".
std::string formatGeneral(double v, int precision);

//- Shortest text that reads back to exactly v (for times and restart data).
std::string formatShortest(double v);

//- Append formatGeneral(v, precision) to s (no allocation per value).
void appendGeneral(std::string& s, double v, int precision);

//- Strict whole-string parse: true and value set when all of text is a
//  decimal number (sign, digits, '.', exponent; no hex, inf or nan).
bool parseDecimal(const std::string& text, double& value);
} // namespace io
} // namespace sphFoam
