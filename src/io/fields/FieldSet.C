#include "fields/FieldSet.H"

#include "error/error.H"

#include <algorithm>
#include <set>

namespace sphFoam
{
namespace io
{
bool validFieldName(const std::string& name)
{
    if (name.empty() || name[0] == '.' || name == "positions") return false;
    for (char c : name)
    {
        if (c == '/' || c == '\\' || c == '\0' || c == ' ' || c == '\t' || c == '\n' || c == '"')
            return false;
    }
    return true;
}

bool FieldSet::found(const std::string& name) const
{
    return name == "positions" || scalars.count(name) || vectors.count(name) || labels.count(name);
}

std::vector<std::string> FieldSet::names() const
{
    std::vector<std::string> n;
    for (const auto& f : scalars) n.push_back(f.first);
    for (const auto& f : vectors) n.push_back(f.first);
    for (const auto& f : labels) n.push_back(f.first);
    std::sort(n.begin(), n.end());
    return n;
}

namespace
{
template<class Map>
void checkKind(const Map& fields, const char* kind, std::size_t n, const std::string& what,
               std::set<std::string>& seen)
{
    for (const auto& f : fields)
    {
        if (!validFieldName(f.first))
        {
            throw FatalError(what + ": invalid field name '" + f.first
                             + "' (must be a plain file name, not 'positions')");
        }
        if (!seen.insert(f.first).second)
        {
            throw FatalError(what + ": field '" + f.first + "' given more than once");
        }
        if (f.second.size() != n)
        {
            throw FatalError(what + ": " + kind + " field '" + f.first + "' has "
                             + std::to_string(f.second.size()) + " values but there are "
                             + std::to_string(n) + " positions");
        }
    }
}
} // namespace

void FieldSet::check(const std::string& what) const
{
    std::set<std::string> seen;
    checkKind(scalars, "scalar", positions.size(), what, seen);
    checkKind(vectors, "vector", positions.size(), what, seen);
    checkKind(labels, "label", positions.size(), what, seen);
}
} // namespace io
} // namespace sphFoam
