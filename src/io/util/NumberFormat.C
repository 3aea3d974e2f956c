#include "util/NumberFormat.H"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sphFoam
{
namespace io
{
void appendGeneral(std::string& s, double v, int precision)
{
    if (precision < 1) precision = 1;
    if (precision > 17) precision = 17;
    char buf[64];
    const int n = std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    s.append(buf, n > 0 ? std::size_t(n) : 0);
}

std::string formatGeneral(double v, int precision)
{
    std::string s;
    appendGeneral(s, v, precision);
    return s;
}

std::string formatShortest(double v)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, r.ptr);
}

bool parseDecimal(const std::string& text, double& value)
{
    if (text.empty()) return false;
    bool digit = false;
    for (char c : text)
    {
        if (c >= '0' && c <= '9') digit = true;
        else if (!(c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-')) return false;
    }
    if (!digit) return false;
    const char* begin = text.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end != begin + text.size() || !std::isfinite(v)) return false;
    value = v;
    return true;
}
} // namespace io
} // namespace sphFoam
