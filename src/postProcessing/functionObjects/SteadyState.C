#include "SteadyState.H"

#include "ChannelMeans.H"
#include "dictionary/Dictionary.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sphFoam
{
SteadyState::SteadyState(const std::string& name, const Dictionary& dict, const FunctionObjectContext& c)
    : FunctionObject(name, dict.getCheck<double>("interval", [](double v) { return v > 0; }, "a positive time (s)")),
      window_(dict.getCheck<double>("window", [](double v) { return v > 0; }, "a positive time window (s)")),
      tolerance_(dict.getCheck<double>("tolerance", [](double v) { return v > 0; }, "a positive relative change")),
      minTime_(dict.getOrDefault<double>("minTime", 0.0))
{
    if (!c.periodic[0])
        dict.fatal("type", "steadyState needs a streamwise-periodic channel (constant/domain periodic (x))");
    length_ = c.upper.x - c.lower.x;
    width_ = c.dimension == 3 ? dict.getCheck<double>("width", [](double v) { return v > 0; }, "the channel width (m)")
                              : 1.0;
    table_ = std::make_unique<io::TableWriter>(
        io::postProcessingFile(c.caseDir, name, c.startTimeName, "steadyState"),
        std::vector<std::string>{"Time", "q", "H", "V", "dq", "dH"},
        std::vector<std::string>{"steadyState: whole-domain discharge q (m^2/s), depth H (m), V = q/H (m/s)",
                                 "dq, dH: (max - min)/mean over the last " + formatScalar(window_) + " s"});
}

void SteadyState::execute(double t, const ParticleSet& fluid)
{
    const ChannelMeans m = channelMeans(fluid, length_, width_);
    samples_.push_back({t, m.q, m.H});
    while (!samples_.empty() && samples_.front().t < t - window_ - 1e-9) samples_.pop_front();

    auto spread = [&](double Sample::*field) {
        double lo = 1e300, hi = -1e300, sum = 0;
        for (const auto& s : samples_) { lo = std::min(lo, s.*field); hi = std::max(hi, s.*field); sum += s.*field; }
        const double mean = sum / double(samples_.size());
        return std::abs(mean) > 0 ? (hi - lo) / std::abs(mean) : 1e300;
    };
    const double dq = spread(&Sample::q), dH = spread(&Sample::H);
    table_->write({t, m.q, m.H, m.V, dq, dH});

    const bool fullWindow = samples_.front().t <= t - window_ + 1e-9;
    if (fullWindow && t >= minTime_ && dq < tolerance_ && dH < tolerance_)
    {
        converged_ = true;
        std::ostringstream os;
        os << name() << ": steady at t = " << t << " s: q = " << m.q << " m^2/s and H = " << m.H
           << " m changed by " << dq * 100 << " % and " << dH * 100 << " % over " << window_ << " s (tolerance "
           << tolerance_ * 100 << " %)";
        reason_ = os.str();
    }
}
} // namespace sphFoam
