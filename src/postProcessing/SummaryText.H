// The summary.dat of a postProcess function: an OpenFOAM dictionary of
// "key value; // what it is" lines, one per result.
#pragma once

#include <sstream>
#include <string>

namespace sphFoam
{
class SummaryText
{
    std::ostringstream os_;

public:
    //- Header: object "summary", location postProcessing/<function>/<time>.
    SummaryText(const std::string& function, const std::string& timeName);
    void put(const std::string& key, double value, const std::string& comment);
    std::string str() const { return os_.str(); }
};
} // namespace sphFoam
