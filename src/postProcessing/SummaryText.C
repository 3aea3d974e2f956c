#include "SummaryText.H"

#include "dictionary/Dictionary.H"

#include <algorithm>

namespace sphFoam
{
SummaryText::SummaryText(const std::string& function, const std::string& timeName)
{
    os_ << foamFileHeader("dictionary", "summary", "postProcessing/" + function + "/" + timeName).toString() << "\n";
}

void SummaryText::put(const std::string& key, double value, const std::string& comment)
{
    std::string kv = key + std::string(16 - std::min<std::size_t>(15, key.size()), ' ') + formatScalar(value, 8) + ";";
    if (kv.size() < 36) kv += std::string(36 - kv.size(), ' ');
    os_ << kv << "// " << comment << "\n";
}
} // namespace sphFoam
