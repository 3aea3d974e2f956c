#include "FunctionObjectTypes.H"

#include "DamBreakFrontFunction.H"
#include "HydrostaticPressureFunction.H"
#include "OpenChannelFunction.H"
#include "SteadyState.H"
#include "WallShearFunction.H"

namespace sphFoam
{
const std::vector<FunctionObjectType>& functionObjectTypes()
{
    // Listed here, not registered by static objects in each file: a static
    // library drops the object files nothing refers to, and their registrations
    // with them.
    static const std::vector<FunctionObjectType> types{SteadyState::typeInfo(), OpenChannelFunction::typeInfo(),
                                                       DamBreakFrontFunction::typeInfo(),
                                                       HydrostaticPressureFunction::typeInfo(),
                                                       WallShearFunction::typeInfo()};
    return types;
}

const FunctionObjectType* findFunctionObjectType(const std::string& name)
{
    for (const auto& t : functionObjectTypes())
        if (t.name == name) return &t;
    return nullptr;
}

std::string functionObjectTypeNames(const std::string& separator)
{
    std::string names;
    for (const auto& t : functionObjectTypes()) names += (names.empty() ? "" : separator) + t.name;
    return names;
}
} // namespace sphFoam
