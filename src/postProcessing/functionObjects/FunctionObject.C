#include "FunctionObject.H"

#include "SteadyState.H"
#include "dictionary/Dictionary.H"

namespace sphFoam
{
const std::vector<std::string>& FunctionObject::types()
{
    static const std::vector<std::string> t{"steadyState"};
    return t;
}

std::unique_ptr<FunctionObject> FunctionObject::New(const std::string& name, const Dictionary& dict,
                                                    const FunctionObjectContext& context)
{
    const std::string type = dict.getWord("type", types());
    if (type == "steadyState") return std::make_unique<SteadyState>(name, dict, context);
    dict.fatal("type", "unknown function object type '" + type + "'");
}

std::vector<std::unique_ptr<FunctionObject>> readFunctionObjects(const Dictionary& controlDict,
                                                                  const FunctionObjectContext& context)
{
    std::vector<std::unique_ptr<FunctionObject>> list;
    const Dictionary* functions = controlDict.findDict("functions");
    if (!functions)
    {
        if (controlDict.found("functions")) controlDict.fatalExpects("functions", "a sub-dictionary of function objects");
        return list;
    }
    for (const Entry& e : functions->entries())
    {
        if (!e.isDict()) functions->fatalExpects(e.keyword(), "a function object sub-dictionary { type ...; }");
        list.push_back(FunctionObject::New(e.keyword(), e.dict(), context));
    }
    return list;
}
} // namespace sphFoam
