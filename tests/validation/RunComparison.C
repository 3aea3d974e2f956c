#include "RunComparison.H"

#include "dictionary/Dictionary.H"
#include "timeFolders/TimeFolderReader.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <unordered_map>

namespace sphFoam::test
{
RunDifference compareRuns(const std::filesystem::path& referenceCase, const std::filesystem::path& otherCase,
                          const std::string& time)
{
    const io::FieldSet s = io::readCloud(referenceCase, time, "fluid");
    const io::FieldSet p = io::readCloud(otherCase, time, "fluid");
    RunDifference d;
    d.reference = s.positions.size();
    d.other = p.positions.size();
    std::unordered_map<long, std::size_t> byId;
    const auto& sid = s.labels.at("id");
    for (std::size_t i = 0; i < sid.size(); ++i) byId[long(sid[i])] = i;
    const auto& pid = p.labels.at("id");
    const auto& sU = s.vectors.at("U");
    const auto& pU = p.vectors.at("U");
    for (std::size_t k = 0; k < pid.size(); ++k)
    {
        const auto it = byId.find(long(pid[k]));
        if (it == byId.end()) { ++d.missing; continue; }
        const std::size_t i = it->second;
        d.maxDx = std::max(d.maxDx, std::sqrt(magSqr(p.positions[k] - s.positions[i])));
        d.maxDU = std::max(d.maxDU, std::sqrt(magSqr(pU[k] - sU[i])));
    }
    for (const auto& u : sU) d.maxU = std::max(d.maxU, std::sqrt(magSqr(u)));
    return d;
}

void expectSameRun(const std::filesystem::path& reference, const std::filesystem::path& yardstick,
                   const std::filesystem::path& candidate, const std::string& time, const std::string& what,
                   const std::string& candidateName, const std::string& yardstickName)
{
    const double dx = Dictionary::read(reference / "constant/domain").get<double>("dx");
    const RunDifference spread = compareRuns(reference, yardstick, time);
    const RunDifference d = compareRuns(reference, candidate, time);
    const double dxBound = std::max(4 * spread.maxDx / dx, 1e-4), dUBound = std::max(4 * spread.maxDU / d.maxU, 1e-4);
    std::cout << "[ figures ] " << what << " at t = " << time << ": " << d.other << " particles (reference "
              << d.reference << "); " << candidateName << ": max |dx| = " << d.maxDx / dx << " dx, max |dU| = "
              << d.maxDU / d.maxU << " of max |U| (" << d.maxU << " m/s); " << yardstickName << ": "
              << spread.maxDx / dx << " dx, " << spread.maxDU / d.maxU << std::endl;
    EXPECT_EQ(d.other, d.reference);
    EXPECT_EQ(d.missing, 0u);
    EXPECT_LE(d.maxDx / dx, dxBound);
    EXPECT_LE(d.maxDU / d.maxU, dUBound);
}
} // namespace sphFoam::test
