// openChannel: the hydraulics of a channel (OpenChannelAnalysis.H: depth,
// discharge, u(z) and nu_t(z), the log-law fit, Manning n, ks, Ce) from the
// fluid in the reach, with the case's g, slope, dx, alpha and C_rough.
// Writes postProcessing/<name>/<time>/{summary.dat, profile.dat, sections.dat}
// (3-D also crossSection.dat, u(y, z), and width.dat, h(y) and q(y); the
// profile is the centreline's with side walls; summary.dat adds B, sideSlope,
// A, P, Q and bedShare, the bed's share of the walls' friction force measured
// by WallShear.H, beside bedShareDesign from system/channelDesign)
// and a row of the log's table per sample; with `average` the sampled times are
// analysed together in end() (each snapshot's particles weighted 1/K: a time
// average), written under the last time and logged as "first-last".
//
//   postProcess -func openChannel [-time RANGES | -latestTime] [-average] [-reach 'x0 x1']
//   functions { hydraulics { type openChannel; interval 1; reach (3 10.8); } }
#pragma once

#include "ChannelReach.H"
#include "FunctionObjectTypes.H"
#include "OpenChannelAnalysis.H"
#include "WallShear.H"

#include <memory>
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
    //- The analysis, with the bed's share of the friction in 3-D (snapshots:
    //  how many times f pools).
    OpenChannelResult analyse(const ParticleSet& f, int snapshots) const;
    void write(const std::string& timeName, const OpenChannelResult& r) const;
    //- 3-D: crossSection.dat (u(y, z)) and width.dat (h, q across the width).
    void writeCrossSection(const std::string& timeName, const CrossSectionResult& c) const;
    void report(const std::string& label, const OpenChannelResult& r) const;
    //- The inputs and the table's header, for the log.
    void printHeader() const;

    std::filesystem::path caseDir_;
    bool writes_;
    OpenChannelInputs inputs_;
    ChannelReach reach_;
    std::unique_ptr<WallShear> wallShear_;   //!< 3-D with friction: the bed's share
    double rho0_ = 1000;
    bool average_;
    //- average: the sampled times' particles, and the first and last time.
    ParticleSet pooled_{"fluid"};
    int samples_ = 0;
    int pooledTimes_ = 0;
    double firstTime_ = 0;
    std::string firstName_, lastName_;
};
} // namespace sphFoam
