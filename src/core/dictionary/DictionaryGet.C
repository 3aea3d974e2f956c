// Typed look-up: Dictionary::get<T> for the types listed in Dictionary.H.
#include "Dictionary.H"
#include "Tokenizer.H"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>

namespace sphFoam
{
namespace
{
using Tokens = std::vector<Token>;
constexpr long maxListSize = 1L << 26;

std::string quoted(const Tokens& t, size_t from, size_t to)
{
    if (from >= t.size() || from >= to) return "nothing";
    std::string s = joinTokens(Tokens(t.begin() + long(from), t.begin() + long(std::min(to, t.size()))));
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return "'" + s + "'";
}

const Tokens& primitive(const Dictionary& d, const std::string& kw, const std::string& what)
{
    const Entry& e = d.lookupEntry(kw);
    if (e.isDict()) d.fatal(kw, "expects " + what + ", got a dictionary");
    return e.tokens();
}

[[noreturn]] void expects(const Dictionary& d, const std::string& kw, const std::string& what, const Tokens& t,
                          size_t from = 0)
{
    d.fatal(kw, "expects " + what + ", got " + quoted(t, from, t.size()));
}

void noTrailing(const Dictionary& d, const std::string& kw, const std::string& what, const Tokens& t, size_t end)
{
    if (end < t.size() && t[end].kind == Token::Kind::punctuation)
        d.fatal(kw, std::string("expects ") + (what[0] == 'i' ? "an " : "a ") + what + ", got " + quoted(t, 0, t.size()));
    if (end < t.size())
        d.fatal(kw, "expects a single " + what + "; missing ';' after '" + t[end - 1].text + "'? (found " +
                        quoted(t, end, t.size()) + " after it)");
}

// index of the matching closer of the opener at i, or npos
size_t matching(const Tokens& t, size_t i)
{
    int depth = 0;
    for (size_t k = i; k < t.size(); ++k)
    {
        if (t[k].isPunct('(') || t[k].isPunct('[') || t[k].isPunct('{')) ++depth;
        else if ((t[k].isPunct(')') || t[k].isPunct(']') || t[k].isPunct('}')) && --depth == 0) return k;
    }
    return std::string::npos;
}

// `nu [dims] v` or `[dims] v`: index of v (0 when not dimensioned)
size_t skipDimensions(const Tokens& t)
{
    size_t i = 0;
    if (t.size() >= 2 && t[0].kind == Token::Kind::word && t[1].isPunct('[')) i = 1;
    if (i < t.size() && t[i].isPunct('['))
    {
        const size_t m = matching(t, i);
        if (m != std::string::npos) return m + 1;
    }
    return 0;
}

bool toLong(const Token& t, long& v)
{
    if (t.kind != Token::Kind::number || !t.integer) return false;
    errno = 0;
    char* end = nullptr;
    v = std::strtol(t.text.c_str(), &end, 10);
    return errno == 0 && end && *end == '\0';
}

long getInteger(const Dictionary& d, const std::string& kw, long lo, long hi, const std::string& what)
{
    const Tokens& t = primitive(d, kw, what);
    long v = 0;
    if (t.empty() || !toLong(t[0], v) || v < lo || v > hi) expects(d, kw, what, t);
    noTrailing(d, kw, "integer", t, 1);
    return v;
}

// Item readers for lists: read at t[i], advance i; false when not an item.
bool readScalar(const Tokens& t, size_t& i, double& v)
{
    if (i >= t.size() || t[i].kind != Token::Kind::number) return false;
    v = t[i++].number;
    return true;
}

bool readInt(const Tokens& t, size_t& i, int& v)
{
    long l = 0;
    if (i >= t.size() || !toLong(t[i], l) || l < INT_MIN || l > INT_MAX) return false;
    v = int(l);
    ++i;
    return true;
}

bool readWord(const Tokens& t, size_t& i, std::string& v)
{
    if (i >= t.size() || t[i].kind == Token::Kind::punctuation) return false;
    v = t[i++].text;
    return true;
}

bool readVector(const Tokens& t, size_t& i, dvec& v)
{
    if (i + 5 > t.size() || !t[i].isPunct('(') || !t[i + 4].isPunct(')')) return false;
    for (int k = 0; k < 3; ++k)
        if (t[i + 1 + size_t(k)].kind != Token::Kind::number) return false;
    v = dvec(t[i + 1].number, t[i + 2].number, t[i + 3].number);
    i += 5;
    return true;
}

template<class T, class Reader>
std::vector<T> getList(const Dictionary& d, const std::string& kw, const std::string& item, Reader read)
{
    const std::string what = "a list ( ... ) of " + item;
    const Tokens& t = primitive(d, kw, what);
    size_t i = 0;
    long n = -1;
    if (t.size() > 1 && t[0].kind == Token::Kind::number && (t[1].isPunct('(') || t[1].isPunct('{')))
    {
        if (!toLong(t[0], n) || n < 0 || n > maxListSize) expects(d, kw, what + " (bad size)", t);
        i = 1;
    }
    std::vector<T> out;
    if (i < t.size() && t[i].isPunct('{') && n >= 0)
    {
        size_t k = i + 1;
        T v{};
        if (!read(t, k, v) || k >= t.size() || !t[k].isPunct('}'))
            expects(d, kw, "a uniform list N{value} of " + item, t);
        out.assign(size_t(n), v);
        noTrailing(d, kw, "list", t, k + 1);
        return out;
    }
    if (i >= t.size() || !t[i].isPunct('(')) expects(d, kw, what, t);
    size_t k = i + 1;
    while (k < t.size() && !t[k].isPunct(')'))
    {
        T v{};
        if (!read(t, k, v)) d.fatal(kw, "expects " + what + ", got " + quoted(t, k, k + 1) + " in the list");
        out.push_back(v);
    }
    if (k >= t.size()) expects(d, kw, what + " closed by ')'", t);
    if (n >= 0 && long(out.size()) != n)
        d.fatal(kw, "expects a list of " + std::to_string(n) + " " + item + " (as its size says), got " +
                        std::to_string(out.size()));
    noTrailing(d, kw, "list", t, k + 1);
    return out;
}
} // namespace

template<> double Dictionary::get<double>(const std::string& kw) const
{
    const Tokens& t = primitive(*this, kw, "a scalar");
    const size_t i = skipDimensions(t);
    if (i >= t.size() || t[i].kind != Token::Kind::number) expects(*this, kw, "a scalar", t, i);
    noTrailing(*this, kw, "scalar", t, i + 1);
    return t[i].number;
}

template<> float Dictionary::get<float>(const std::string& kw) const { return float(get<double>(kw)); }

template<> long Dictionary::get<long>(const std::string& kw) const
{
    return getInteger(*this, kw, LONG_MIN, LONG_MAX, "an integer");
}

template<> int Dictionary::get<int>(const std::string& kw) const
{
    return int(getInteger(*this, kw, INT_MIN, INT_MAX, "an integer"));
}

template<> unsigned Dictionary::get<unsigned>(const std::string& kw) const
{
    return unsigned(getInteger(*this, kw, 0, long(UINT_MAX), "a non-negative integer"));
}

template<> bool Dictionary::get<bool>(const std::string& kw) const
{
    const std::string what = "a switch (true/false, on/off, yes/no)";
    const Tokens& t = primitive(*this, kw, what);
    if (t.empty()) expects(*this, kw, what, t);
    bool v = false;
    long l = 0;
    const std::string& s = t[0].text;
    if (t[0].kind == Token::Kind::word &&
        (s == "true" || s == "on" || s == "yes" || s == "y" || s == "t"))
        v = true;
    else if (t[0].kind == Token::Kind::word &&
             (s == "false" || s == "off" || s == "no" || s == "n" || s == "f" || s == "none"))
        v = false;
    else if (toLong(t[0], l) && (l == 0 || l == 1))
        v = l == 1;
    else
        expects(*this, kw, what, t);
    noTrailing(*this, kw, "switch", t, 1);
    return v;
}

template<> std::string Dictionary::get<std::string>(const std::string& kw) const
{
    const Tokens& t = primitive(*this, kw, "a word");
    if (t.empty() || t[0].kind == Token::Kind::punctuation) expects(*this, kw, "a word", t);
    noTrailing(*this, kw, "word", t, 1);
    return t[0].text;
}

template<> dvec Dictionary::get<dvec>(const std::string& kw) const
{
    const std::string what = "a vector (x y z)";
    const Tokens& t = primitive(*this, kw, what);
    size_t i = 0;
    dvec v;
    if (!readVector(t, i, v))
    {
        if (!t.empty() && t[0].isPunct('('))
        {
            const size_t m = matching(t, 0);
            expects(*this, kw, what, Tokens(t.begin(), m == std::string::npos ? t.end() : t.begin() + long(m) + 1));
        }
        expects(*this, kw, what, t);
    }
    noTrailing(*this, kw, "vector", t, i);
    return v;
}

template<> std::vector<double> Dictionary::get<std::vector<double>>(const std::string& kw) const
{
    return getList<double>(*this, kw, "scalars", readScalar);
}

template<> std::vector<int> Dictionary::get<std::vector<int>>(const std::string& kw) const
{
    return getList<int>(*this, kw, "integers", readInt);
}

template<> std::vector<std::string> Dictionary::get<std::vector<std::string>>(const std::string& kw) const
{
    return getList<std::string>(*this, kw, "words", readWord);
}

template<> std::vector<dvec> Dictionary::get<std::vector<dvec>>(const std::string& kw) const
{
    return getList<dvec>(*this, kw, "vectors (x y z)", readVector);
}

template<> DimensionSet Dictionary::get<DimensionSet>(const std::string& kw) const
{
    const std::string what = "dimensions [M L T Theta N I J]";
    const Tokens& t = primitive(*this, kw, what);
    size_t i = (t.size() >= 2 && t[0].kind == Token::Kind::word && t[1].isPunct('[')) ? 1 : 0;
    const size_t m = i < t.size() && t[i].isPunct('[') ? matching(t, i) : std::string::npos;
    const size_t n = m == std::string::npos ? 0 : m - i - 1;
    if (n != 7 && n != 5) expects(*this, kw, what, t);
    DimensionSet d;
    for (size_t k = 0; k < n; ++k)
    {
        const Token& x = t[i + 1 + k];
        if (x.kind != Token::Kind::number) expects(*this, kw, what, t);
        d.exponents[k] = x.number;
    }
    // a dimensioned scalar may follow: `nu [0 2 -1 0 0 0 0] 1e-6`
    size_t end = m + 1;
    if (end < t.size() && t[end].kind == Token::Kind::number) ++end;
    noTrailing(*this, kw, "dimension set", t, end);
    return d;
}

std::string Dictionary::getWord(const std::string& kw, const std::vector<std::string>& valid) const
{
    const std::string s = get<std::string>(kw);
    if (std::find(valid.begin(), valid.end(), s) == valid.end())
    {
        std::string list;
        for (const std::string& v : valid) list += (list.empty() ? "" : " ") + v;
        fatal(kw, "expects one of (" + list + "), got '" + s + "'");
    }
    return s;
}

std::string Dictionary::getWordOrDefault(const std::string& kw, const std::vector<std::string>& valid,
                                         const std::string& deflt) const
{
    return found(kw) ? getWord(kw, valid) : deflt;
}
} // namespace sphFoam
