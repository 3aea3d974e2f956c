// hydrostaticPressure: the interior pressure of still water against
// rho0 g (H - z), each particle averaged over the sampled times
// (HydrostaticPressure.H), as a fraction of rho0 g H, in end(). The walls come
// from the case's first time folder. Writes postProcessing/<name>/<last
// sampled time>/summary.dat. postProcess without -time takes the latest time.
//
//   postProcess -func hydrostaticPressure [-time RANGES] [-margin m]
//   functions { tank { type hydrostaticPressure; interval 0.25; margin 0.15; } }
#pragma once

#include "FunctionObjectTypes.H"
#include "HydrostaticPressure.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphFoam
{
class HydrostaticPressureFunction final : public FunctionObject
{
public:
    HydrostaticPressureFunction(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);
    static FunctionObjectType typeInfo();
    void end() override;

private:
    void execute(double t, const ParticleSet& fluid) override;

    std::filesystem::path caseDir_;
    bool writes_;
    validation::HydrostaticInputs inputs_;
    ParticleSet walls_;
    std::vector<ParticleSet> snapshots_;
    std::string firstName_, lastName_;
};
} // namespace sphFoam
