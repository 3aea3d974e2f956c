// The time loop of sphFoam: read the case, pick the back end and integrator,
// step to endTime, write time folders and VTK per controlDict, log progress,
// and report pair interactions and GPIPS at the end.
#pragma once

#include "Backend.H"
#include "case/SceneParameters.H"

#include <filesystem>
#include <functional>
#include <memory>

namespace sphFoam
{
class ArgList;
class ParticleSet;

using BackendFactory =
    std::function<std::unique_ptr<Backend>(const SceneParameters&, const ParticleSet&, const ParticleSet&)>;

struct RunSummary
{
    long steps = 0;
    unsigned long long pairs = 0;   //!< pair interactions evaluated (within the support)
    double loopSeconds = 0;
    //- Of loopSeconds: writes, run-time guard checks and function objects
    //  (everything that brings the state to the host), the rest is stepping.
    double hostSeconds = 0;
    double gpips() const { return loopSeconds > 0 ? double(pairs) / loopSeconds * 1e-9 : 0; }
    //- Pair interactions per second of stepping alone (the back end's throughput).
    double steppingGpips() const
    {
        const double s = loopSeconds - hostSeconds;
        return s > 0 ? double(pairs) / s * 1e-9 : 0;
    }
};

//- Where and how runSph runs: the case directory (a parallel rank's
//  processorN/, else -case), and whether the controlDict's functions run.
struct RunOptions
{
    std::filesystem::path caseDir;
    bool functionObjects = true;
    //- The largest of a value over the ranks (collective; parallel runs only).
    std::function<double(double)> maxOverRanks;
    //- The sum of a value over the ranks (function objects of a parallel run).
    std::function<double(double)> sumOverRanks;
    //- Where function objects write postProcessing/ (empty: caseDir), and whether this rank does.
    std::filesystem::path functionObjectDir;
    bool writesTables = true;
};

//- Run the case of args; returns the summary. Throws FatalError on bad input.
RunSummary runSph(const ArgList& args, const BackendFactory& factory);
//- The same in options.caseDir (-noFunctionObjects also turns the functions off).
RunSummary runSph(const ArgList& args, const BackendFactory& factory, const RunOptions& options);
} // namespace sphFoam
