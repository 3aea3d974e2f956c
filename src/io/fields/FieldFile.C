#include "fields/FieldFile.H"

#include "error/error.H"
#include "util/AtomicFile.H"
#include "util/NumberFormat.H"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace fs = std::filesystem;

namespace sphFoam
{
namespace io
{
const char* fieldClassName(FieldKind k)
{
    switch (k)
    {
        case FieldKind::scalar: return "scalarField";
        case FieldKind::vector: return "vectorField";
        case FieldKind::label: return "labelField";
    }
    return "";
}

std::size_t FieldData::size() const
{
    switch (kind)
    {
        case FieldKind::scalar: return scalars.size();
        case FieldKind::vector: return vectors.size();
        case FieldKind::label: return labels.size();
    }
    return 0;
}

namespace
{
bool hostLittleEndian()
{
    const std::uint16_t one = 1;
    unsigned char b;
    std::memcpy(&b, &one, 1);
    return b == 1;
}

// Append the little-endian bytes of a trivially copyable value.
template<class T>
void appendLE(std::string& s, T v)
{
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (!hostLittleEndian()) std::reverse(b, b + sizeof(T));
    s.append(b, sizeof(T));
}

template<class T>
T readLE(const char* p)
{
    char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (!hostLittleEndian()) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

std::string header(const std::string& object, const std::string& location, FieldKind kind,
                   StreamFormat format)
{
    FoamHeader h;
    h.format = format;
    h.className = fieldClassName(kind);
    h.location = location;
    h.object = object;
    if (format == StreamFormat::binary) h.arch = binaryArch();
    return foamHeaderText(h);
}

// Body of a list: count, then values in ascii or binary; append to s.
template<class T, class AppendAscii, class AppendBinary>
void appendList(std::string& s, const std::vector<T>& values, StreamFormat format,
                AppendAscii ascii, AppendBinary binary)
{
    s += '\n';
    s += std::to_string(values.size());
    s += '\n';
    if (format == StreamFormat::ascii)
    {
        s += "(\n";
        for (const T& v : values)
        {
            ascii(s, v);
            s += '\n';
        }
        s += ")\n";
    }
    else if (!values.empty())
    {
        s += '(';
        for (const T& v : values) binary(s, v);
        s += ")\n";
    }
    s += "\n\n";
    s += foamFileEnd();
}

void writeText(const fs::path& file, const std::string& text)
{
    writeFile(file, text);
}
} // namespace

std::string scalarFieldText(const std::string& object, const std::string& location,
                            const std::vector<double>& values, StreamFormat format, int precision)
{
    std::string s = header(object, location, FieldKind::scalar, format);
    s.reserve(s.size() + values.size() * (format == StreamFormat::ascii ? std::size_t(precision + 7) : 8));
    appendList(s, values, format,
               [precision](std::string& o, double v) { appendGeneral(o, v, precision); },
               [](std::string& o, double v) { appendLE<double>(o, v); });
    return s;
}

std::string vectorFieldText(const std::string& object, const std::string& location,
                            const std::vector<dvec>& values, StreamFormat format, int precision)
{
    std::string s = header(object, location, FieldKind::vector, format);
    s.reserve(s.size() + values.size() * (format == StreamFormat::ascii ? std::size_t(3 * precision + 23) : 24));
    appendList(s, values, format,
               [precision](std::string& o, const dvec& v) {
                   o += '(';
                   appendGeneral(o, v.x, precision);
                   o += ' ';
                   appendGeneral(o, v.y, precision);
                   o += ' ';
                   appendGeneral(o, v.z, precision);
                   o += ')';
               },
               [](std::string& o, const dvec& v) {
                   appendLE<double>(o, v.x);
                   appendLE<double>(o, v.y);
                   appendLE<double>(o, v.z);
               });
    return s;
}

std::string labelFieldText(const std::string& object, const std::string& location,
                           const std::vector<int>& values, StreamFormat format)
{
    std::string s = header(object, location, FieldKind::label, format);
    appendList(s, values, format,
               [](std::string& o, int v) { o += std::to_string(v); },
               [](std::string& o, int v) { appendLE<std::int32_t>(o, std::int32_t(v)); });
    return s;
}

void writeScalarField(const fs::path& file, const std::string& location,
                      const std::vector<double>& values, StreamFormat format, int precision)
{
    writeText(file, scalarFieldText(file.filename().string(), location, values, format, precision));
}

void writeVectorField(const fs::path& file, const std::string& location,
                      const std::vector<dvec>& values, StreamFormat format, int precision)
{
    writeText(file, vectorFieldText(file.filename().string(), location, values, format, precision));
}

void writeLabelField(const fs::path& file, const std::string& location,
                     const std::vector<int>& values, StreamFormat format)
{
    writeText(file, labelFieldText(file.filename().string(), location, values, format));
}

// ---------------------------------------------------------------------------
// Reading

namespace
{
class BodyParser
{
public:
    BodyParser(const std::string& text, const std::string& file, const FoamHeader& h, FieldKind kind,
               FieldData& out)
        : t_(text), file_(file), h_(h), kind_(kind), out_(out), pos_(h.bodyStart)
    {}

    void parse()
    {
        skip();
        long long count = -1;
        if (pos_ < t_.size() && t_[pos_] >= '0' && t_[pos_] <= '9')
        {
            const std::size_t start = pos_;
            while (pos_ < t_.size() && t_[pos_] >= '0' && t_[pos_] <= '9') ++pos_;
            errno = 0;
            count = std::strtoll(t_.c_str() + start, nullptr, 10);
            if (errno == ERANGE || count > INT_MAX)
            {
                fail(start, "list size " + t_.substr(start, pos_ - start) + " is too large");
            }
        }
        else if (pos_ >= t_.size() || t_[pos_] != '(')
        {
            fail(pos_, "expected the number of values followed by '(', got " + near(pos_));
        }

        if (h_.format == StreamFormat::binary) parseBinary(count);
        else parseAscii(count);

        skip();
        if (pos_ < t_.size())
        {
            fail(pos_, "unexpected " + near(pos_) + " after the list");
        }
    }

private:
    const std::string& t_;
    const std::string& file_;
    const FoamHeader& h_;
    FieldKind kind_;
    FieldData& out_;
    std::size_t pos_;

    [[noreturn]] void fail(std::size_t pos, const std::string& what) const
    {
        throw FatalIOError(file_, lineOf(t_, pos), "", what);
    }

    std::string near(std::size_t pos) const
    {
        if (pos >= t_.size()) return "end of file";
        std::size_t e = pos;
        while (e < t_.size() && e - pos < 20 && !std::isspace(static_cast<unsigned char>(t_[e]))) ++e;
        if (e == pos) e = pos + 1;
        return "'" + t_.substr(pos, e - pos) + "'";
    }

    void skip() { pos_ = skipSpaceAndComments(t_, pos_); }

    void reserve(std::size_t n)
    {
        switch (kind_)
        {
            case FieldKind::scalar: out_.scalars.reserve(n); break;
            case FieldKind::vector: out_.vectors.reserve(n); break;
            case FieldKind::label: out_.labels.reserve(n); break;
        }
    }

    double binaryScalar(const char* p) const
    {
        return h_.scalarBytes == 4 ? double(readLE<float>(p)) : readLE<double>(p);
    }

    void parseBinary(long long count)
    {
        if (count < 0)
        {
            fail(pos_, "binary list without a size");
        }
        skip();
        if (count == 0)
        {
            // OpenFOAM writes nothing after 0; accept "()" too.
            if (pos_ + 1 < t_.size() && t_[pos_] == '(' && t_[pos_ + 1] == ')') pos_ += 2;
            return;
        }
        if (pos_ >= t_.size() || t_[pos_] != '(')
        {
            fail(pos_, "expected '(' before " + std::to_string(count) + " binary values, got " + near(pos_));
        }
        ++pos_;
        const std::size_t s = std::size_t(h_.scalarBytes);
        const std::size_t elem = kind_ == FieldKind::scalar ? s
                               : kind_ == FieldKind::vector ? 3 * s
                               : std::size_t(h_.labelBytes);
        const std::size_t n = std::size_t(count);
        const std::size_t need = n * elem;
        const std::size_t have = t_.size() - pos_;
        if (have < need + 1)
        {
            fail(pos_, "truncated binary data: " + std::to_string(n) + " " + fieldClassName(kind_)
                           + " values need " + std::to_string(need) + " bytes and ')', only "
                           + std::to_string(have) + " bytes present");
        }
        const char* p = t_.data() + pos_;
        reserve(n);
        for (std::size_t i = 0; i < n; ++i, p += elem)
        {
            switch (kind_)
            {
                case FieldKind::scalar: out_.scalars.push_back(binaryScalar(p)); break;
                case FieldKind::vector:
                    out_.vectors.emplace_back(binaryScalar(p), binaryScalar(p + s), binaryScalar(p + 2 * s));
                    break;
                case FieldKind::label:
                {
                    const long long v = h_.labelBytes == 8 ? (long long)readLE<std::int64_t>(p)
                                                           : (long long)readLE<std::int32_t>(p);
                    if (v < INT_MIN || v > INT_MAX) fail(pos_, "label value out of 32-bit range");
                    out_.labels.push_back(int(v));
                    break;
                }
            }
        }
        pos_ += need;
        if (t_[pos_] != ')')
        {
            fail(pos_, "expected ')' after " + std::to_string(n)
                           + " binary values: the list size does not match the data");
        }
        ++pos_;
    }

    // One word of ascii text ending at white space or punctuation.
    std::string word(std::size_t& start)
    {
        skip();
        start = pos_;
        while (pos_ < t_.size())
        {
            const char c = t_[pos_];
            if (std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == '{' || c == '}'
                || c == ';')
                break;
            ++pos_;
        }
        return t_.substr(start, pos_ - start);
    }

    double asciiScalar()
    {
        std::size_t start;
        const std::string w = word(start);
        if (w.empty()) fail(start, "expected a number, got " + near(start));
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (end != w.c_str() + w.size())
        {
            fail(start, "expected a number, got '" + w + "'");
        }
        return v;
    }

    int asciiLabel()
    {
        std::size_t start;
        const std::string w = word(start);
        if (w.empty()) fail(start, "expected an integer, got " + near(start));
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(w.c_str(), &end, 10);
        if (end != w.c_str() + w.size())
        {
            fail(start, "expected an integer, got '" + w + "'");
        }
        if (errno == ERANGE || v < INT_MIN || v > INT_MAX)
        {
            fail(start, "integer '" + w + "' out of 32-bit range");
        }
        return int(v);
    }

    void expect(char c, const char* what)
    {
        skip();
        if (pos_ >= t_.size() || t_[pos_] != c)
        {
            fail(pos_, std::string("expected '") + c + "' " + what + ", got " + near(pos_));
        }
        ++pos_;
    }

    void asciiValue()
    {
        switch (kind_)
        {
            case FieldKind::scalar: out_.scalars.push_back(asciiScalar()); break;
            case FieldKind::label: out_.labels.push_back(asciiLabel()); break;
            case FieldKind::vector:
            {
                expect('(', "to open a vector");
                const double x = asciiScalar();
                const double y = asciiScalar();
                const double z = asciiScalar();
                expect(')', "to close a vector of 3 components");
                out_.vectors.emplace_back(x, y, z);
                break;
            }
        }
    }

    void parseAscii(long long count)
    {
        skip();
        if (count >= 0 && pos_ < t_.size() && t_[pos_] == '{')
        {
            // Uniform list N{value}
            ++pos_;
            asciiValue();
            expect('}', "to close a uniform list");
            const std::size_t n = std::size_t(count);
            switch (kind_)
            {
                case FieldKind::scalar: out_.scalars.assign(n, out_.scalars.back()); break;
                case FieldKind::vector: out_.vectors.assign(n, out_.vectors.back()); break;
                case FieldKind::label: out_.labels.assign(n, out_.labels.back()); break;
            }
            return;
        }
        const std::size_t open = pos_;
        expect('(', "to open the list");
        if (count > 0) reserve(std::size_t(count));
        std::size_t n = 0;
        for (;;)
        {
            skip();
            if (pos_ >= t_.size())
            {
                fail(pos_, "end of file inside the list opened at line " + std::to_string(lineOf(t_, open))
                               + (count >= 0 ? " (" + std::to_string(n) + " of " + std::to_string(count)
                                                   + " values read)"
                                             : std::string()));
            }
            if (t_[pos_] == ')') break;
            asciiValue();
            ++n;
        }
        if (count >= 0 && n != std::size_t(count))
        {
            fail(pos_, "count mismatch: the list size is " + std::to_string(count) + " but "
                           + std::to_string(n) + " values were found");
        }
        ++pos_;
    }
};
} // namespace

FieldData parseFieldFile(const std::string& text, const std::string& fileName)
{
    FieldData d;
    d.header = readFoamHeader(text, fileName);
    const std::string& c = d.header.className;
    if (c == "scalarField") d.kind = FieldKind::scalar;
    else if (c == "vectorField") d.kind = FieldKind::vector;
    else if (c == "labelField") d.kind = FieldKind::label;
    else
    {
        throw FatalIOError(fileName, lineOf(text, d.header.bodyStart), "class",
                           "expects scalarField, vectorField or labelField, got '" + c + "'");
    }
    BodyParser(text, fileName, d.header, d.kind, d).parse();
    return d;
}

FieldData readFieldFile(const fs::path& file)
{
    return parseFieldFile(readFile(file), file.string());
}
} // namespace io
} // namespace sphFoam
