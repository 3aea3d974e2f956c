// Two runs of one case compared particle by particle (matched by id) at one
// time: the yardstick of the tests that change only the summation order (2
// ranks against 1, 2 threads against 1, the GPU against the CPU).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace sphFoam::test
{
struct RunDifference
{
    std::size_t reference = 0, other = 0, missing = 0;
    double maxDx = 0;       //!< max |x_other - x_ref| (m)
    double maxDU = 0;       //!< max |U_other - U_ref| (m/s)
    double maxU = 0;        //!< max |U_ref|
};

//- The fluid clouds of two cases at `time`.
RunDifference compareRuns(const std::filesystem::path& referenceCase, const std::filesystem::path& otherCase,
                          const std::string& time);

//- `candidate` must match `reference` as closely as `yardstick` does, within a
//  factor 4 (and 1e-4 dx, 1e-4 max|U| where the yardstick's spread is smaller
//  still), with the same particles. Prints the figures under `what`.
void expectSameRun(const std::filesystem::path& reference, const std::filesystem::path& yardstick,
                   const std::filesystem::path& candidate, const std::string& time, const std::string& what,
                   const std::string& candidateName, const std::string& yardstickName);
} // namespace sphFoam::test
