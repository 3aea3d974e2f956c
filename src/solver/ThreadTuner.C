#include "ThreadTuner.H"

#include "dictionary/Dictionary.H"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace sphFoam
{
ThreadTuner::ThreadTuner(int most, bool tune) : tune_(tune && most > 1), current_(std::max(1, most)), chosen_(current_)
{
    for (int t = 1; t < most; t *= 2) candidates_.push_back(t);
    candidates_.push_back(std::max(1, most));
    medians_.assign(candidates_.size(), 0.0);
    if (!tune_) probing_ = candidates_.size();
}

ThreadTuner ThreadTuner::fromControlDict(const Dictionary& d, bool countFree)
{
    const int most = omp_get_max_threads();   // OMP_NUM_THREADS, or the processors
    if (!d.found("threads"))
        return ThreadTuner(most, countFree && !std::getenv("OMP_NUM_THREADS"));
    const std::string w = d.get<std::string>("threads");
    if (w == "auto") return ThreadTuner(most, countFree);
    char* end = nullptr;
    const long n = std::strtol(w.c_str(), &end, 10);
    if (end == w.c_str() || *end != '\0' || n < 1 || n > 4096)
        d.fatalExpects("threads", "auto or a thread count (a positive integer)");
    return ThreadTuner(int(n), false);
}

void ThreadTuner::beforeStep()
{
    current_ = probing_ < candidates_.size() ? candidates_[probing_] : chosen_;
    if (omp_get_max_threads() != current_) omp_set_num_threads(current_);
}

std::string ThreadTuner::afterStep(double seconds)
{
    if (!tune_) return {};
    if (probing_ == candidates_.size())
    {
        if (++held_ < hold_) return {};
        held_ = 0;
        probing_ = 0;   // probe again: the load on the machine may have changed
        return {};
    }
    times_.push_back(seconds);
    if (int(times_.size()) < probeSteps) return {};
    std::nth_element(times_.begin(), times_.begin() + probeSteps / 2, times_.end());
    medians_[probing_] = times_[probeSteps / 2];
    times_.clear();
    return ++probing_ == candidates_.size() ? choose() : std::string();
}

std::string ThreadTuner::choose()
{
    const std::size_t best = std::size_t(std::min_element(medians_.begin(), medians_.end()) - medians_.begin());
    const int previous = chosen_;
    chosen_ = candidates_[best];
    hold_ = chosen_ == previous ? std::min(2 * hold_, longestHold) : firstHold;
    if (chosen_ == previous && reported_) return {};
    reported_ = true;
    std::ostringstream os;
    os << "threads: " << chosen_ << " (ms a step:";
    for (std::size_t c = 0; c < candidates_.size(); ++c)
    {
        char ms[32];
        std::snprintf(ms, sizeof ms, " %d: %.3g", candidates_[c], 1e3 * medians_[c]);
        os << ms << (c + 1 < candidates_.size() ? "," : ")");
    }
    return os.str();
}

std::string ThreadTuner::describe() const
{
    if (tune_) return "threads auto: measured among 1 to " + std::to_string(candidates_.back()) + " as the run goes";
    return std::to_string(current_) + " thread(s)";
}
} // namespace sphFoam
