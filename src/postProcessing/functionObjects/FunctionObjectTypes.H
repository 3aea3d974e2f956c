// The table of function object types: OpenFOAM's run-time selection by name.
// Each type says what it is and which keywords it reads (so that postProcess
// -help lists them and turns command-line options into them), and makes its
// object. One entry per type in FunctionObjectTypes.C; an entry is the type's
// own static typeInfo().
#pragma once

#include "FunctionObject.H"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sphFoam
{
//- A keyword of a function object's dictionary.
struct FunctionObjectOption
{
    //- How a command-line or -func value becomes dictionary text: a switch
    //  (true/false; a bare -option is true), a scalar as written, a text (a
    //  file name: quoted), two scalars 'a b' (the list (a b)).
    enum class Kind { switchOption, scalar, text, scalarPair };
    std::string keyword, argName, help;
    Kind kind = Kind::scalar;
    //- Also a postProcess option -keyword (the ones postProcess has always had);
    //  the others only as -func 'type(keyword=value)'.
    bool commandLine = false;
};

struct FunctionObjectType
{
    using Maker = std::function<std::unique_ptr<FunctionObject>(const std::string& name, const Dictionary& dict,
                                                                const FunctionObjectContext& context)>;
    std::string name;          //!< the `type` keyword's value, and postProcess -func's name
    std::string description;   //!< one line for -help
    std::vector<FunctionObjectOption> options;
    //- postProcess without -time or -latestTime takes the latest time alone
    //  (else every time).
    bool latestTimeByDefault = false;
    Maker make;
};

//- Every type, in the order -help lists them.
const std::vector<FunctionObjectType>& functionObjectTypes();
//- Null when no type has that name.
const FunctionObjectType* findFunctionObjectType(const std::string& name);
//- The names joined by separator (for messages).
std::string functionObjectTypeNames(const std::string& separator = ", ");

//- typeInfo()'s maker for a class constructed as T(name, dict, context).
template<class T>
FunctionObjectType::Maker makerOf()
{
    return [](const std::string& name, const Dictionary& dict, const FunctionObjectContext& context) {
        return std::unique_ptr<FunctionObject>(std::make_unique<T>(name, dict, context));
    };
}
} // namespace sphFoam
