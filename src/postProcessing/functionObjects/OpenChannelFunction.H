// openChannel: the hydraulics of a channel (OpenChannelAnalysis.H: depth,
// discharge, u(z) and nu_t(z), the log-law fit, Manning n, ks, Ce) from the
// fluid in the reach, with the case's g, slope, dx, alpha and C_rough.
// Writes postProcessing/<name>/<time>/{summary.dat, profile.dat, sections.dat}
// and a row of the log's table per sample; with `average` the sampled times are
// analysed together in end() (each snapshot's particles weighted 1/K: a time
// average), written under the last time and logged as "first-last".
//
//   postProcess -func openChannel [-time RANGES | -latestTime] [-average] [-reach 'x0 x1']
//   functions { hydraulics { type openChannel; interval 1; reach (3 10.8); } }
#pragma once

#include "FunctionObjectTypes.H"
#include "OpenChannelAnalysis.H"

#include <string>

namespace sphFoam
{
class OpenChannelFunction final : public FunctionObject
{
public:
    OpenChannelFunction(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);
    static FunctionObjectType typeInfo();
    void end() override;

private:
    void execute(double t, const ParticleSet& fluid) override;
    //- The fluid particles within the reach (an inlet's buffer never counts).
    ParticleSet inReach(const ParticleSet& fluid) const;
    void write(const std::string& timeName, const OpenChannelResult& r) const;
    void report(const std::string& label, const OpenChannelResult& r) const;
    //- The inputs and the table's header, for the log.
    void printHeader() const;

    std::filesystem::path caseDir_;
    bool writes_;
    OpenChannelInputs inputs_;
    double x0_ = 0, x1_ = 0;
    bool wholeDomain_ = true;   //!< no reach: nothing filtered
    bool average_;
    //- average: the sampled times' particles, and the first and last time.
    ParticleSet pooled_{"fluid"};
    int samples_ = 0;
    int pooledTimes_ = 0;
    double firstTime_ = 0;
    std::string firstName_, lastName_;
};
} // namespace sphFoam
