// Test helper: compare two dictionaries recursively (keywords in order, token
// streams with numbers compared numerically). Returns "" when equal, else the
// first difference.
#pragma once

#include "dictionary/Dictionary.H"

#include <cmath>
#include <string>

namespace sphFoamTest
{
inline bool sameToken(const sphFoam::Token& a, const sphFoam::Token& b, double relTol)
{
    using K = sphFoam::Token::Kind;
    if (a.kind != b.kind) return false;
    if (a.kind != K::number) return a.text == b.text;
    const double scale = std::fmax(std::fabs(a.number), std::fabs(b.number));
    return std::fabs(a.number - b.number) <= relTol * scale;
}

inline std::string tokensText(const std::vector<sphFoam::Token>& t)
{
    std::string s;
    for (const auto& x : t) s += (s.empty() ? "" : " ") + x.text;
    return s;
}

inline std::string compareDicts(const sphFoam::Dictionary& a, const sphFoam::Dictionary& b,
                                double relTol = 1e-12, bool ignoreHeader = true, const std::string& scope = "")
{
    std::vector<std::string> ka, kb;
    for (const auto& k : a.toc()) if (!(ignoreHeader && scope.empty() && k == "FoamFile")) ka.push_back(k);
    for (const auto& k : b.toc()) if (!(ignoreHeader && scope.empty() && k == "FoamFile")) kb.push_back(k);
    auto list = [](const std::vector<std::string>& v)
    {
        std::string s;
        for (const auto& x : v) s += " " + x;
        return s;
    };
    if (ka != kb) return "in '" + scope + "': keywords differ:" + list(ka) + " |" + list(kb);
    for (const std::string& k : ka)
    {
        const sphFoam::Entry& ea = *a.findEntry(k);
        const sphFoam::Entry& eb = *b.findEntry(k);
        const std::string where = scope.empty() ? k : scope + "." + k;
        if (ea.isDict() != eb.isDict()) return "'" + where + "': dictionary vs primitive";
        if (ea.isDict())
        {
            const std::string d = compareDicts(ea.dict(), eb.dict(), relTol, ignoreHeader, where);
            if (!d.empty()) return d;
            continue;
        }
        const auto& ta = ea.tokens();
        const auto& tb = eb.tokens();
        bool same = ta.size() == tb.size();
        for (size_t i = 0; same && i < ta.size(); ++i) same = sameToken(ta[i], tb[i], relTol);
        if (!same) return "'" + where + "': '" + tokensText(ta) + "' vs '" + tokensText(tb) + "'";
    }
    return "";
}
} // namespace sphFoamTest
