// postProcess -func's argument, OpenFOAM-style: NAME or 'NAME(key=value, ...)',
// and the dictionary of that function: its type, the -func arguments and the
// postProcess options it reads (-average, -reach, ...: each function's
// commandLine options, FunctionObjectTypes.H). A key or option the function
// does not read is an error naming the ones it does.
#pragma once

#include "FunctionObjectTypes.H"

#include "dictionary/Dictionary.H"

#include <string>
#include <utility>
#include <vector>

namespace sphFoam
{
class ArgList;

struct FunctionCall
{
    std::string name;
    std::vector<std::pair<std::string, std::string>> arguments;   //!< key, value text as written
};

//- "openChannel" or "openChannel(average=true, reach=3 10.8)": commas inside
//  parentheses belong to the value. FatalError on anything else.
FunctionCall parseFunctionCall(const std::string& text);

//- `type NAME;` then the call's arguments and the options of args that the
//  type reads, as dictionary entries (errors name "postProcess -func NAME").
Dictionary functionDictionary(const FunctionObjectType& type, const FunctionCall& call, const ArgList& args);
} // namespace sphFoam
