// Dam break against Martin & Moyce (1952) (issue "SPH core", Done-when 5):
// surge front Z = x_front/a over T = t sqrt(2g/a) in [0.8, 3], the front being
// the largest x of the fluid. Raw RMS <= 0.25 and, after the best single time
// shift, RMS <= 0.08 (PySPH 1.0b1 WCSPH: 0.25 raw, 0.05 shifted at dx = 0.03 m).
#include "CaseRunner.H"

#include "timeFolders/TimeFolderReader.H"
#include "timeFolders/TimeName.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace sphFoam;

namespace
{
struct Point { double T, Z; };

std::vector<Point> martinMoyce()
{
    std::ifstream in(std::string(SPHFOAM_TEST_DATA) + "/reference/martin_moyce_1952.csv");
    std::vector<Point> pts;
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
        std::stringstream ss(line);
        Point p;
        char comma;
        ss >> p.T >> comma >> p.Z;
        pts.push_back(p);
    }
    return pts;
}

//- Linear interpolation of the simulated front; NaN outside its range.
double interpolate(const std::vector<Point>& s, double T)
{
    if (s.empty() || T < s.front().T || T > s.back().T) return NAN;
    auto hi = std::lower_bound(s.begin(), s.end(), T, [](const Point& p, double t) { return p.T < t; });
    if (hi == s.begin()) return hi->Z;
    auto lo = hi - 1;
    return lo->Z + (hi->Z - lo->Z) * (T - lo->T) / (hi->T - lo->T);
}

double rms(const std::vector<Point>& sim, const std::vector<Point>& ref, double shift)
{
    double s2 = 0;
    int n = 0;
    for (const auto& r : ref)
    {
        const double z = interpolate(sim, r.T + shift);
        if (std::isnan(z)) return NAN;
        s2 += (z - r.Z) * (z - r.Z);
        ++n;
    }
    return std::sqrt(s2 / n);
}
} // namespace

TEST(DamBreak, surgeFrontFollowsMartinMoyce)
{
    const double a = 1.0, g = 9.81;
    test::CaseRunner c("damBreak/damBreak2D", "damBreak");
    ASSERT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
    ASSERT_EQ(c.run("sphFoam"), 0) << c.logTail("sphFoam");

    std::vector<Point> sim;
    for (const auto& t : io::listTimeFolders(c.dir()))
    {
        const io::FieldSet f = io::readCloud(c.dir(), t.name, "fluid");
        double front = -1e300;
        for (const auto& x : f.positions) front = std::max(front, x.x);
        sim.push_back({t.value * std::sqrt(2 * g / a), front / a});
    }
    std::vector<Point> ref;
    for (const auto& p : martinMoyce())
        if (p.T >= 0.8 && p.T <= 3.0) ref.push_back(p);
    ASSERT_GE(ref.size(), 3u);
    ASSERT_GE(sim.size(), 20u);

    const double raw = rms(sim, ref, 0.0);
    double best = raw, bestShift = 0;
    for (double shift = -0.6; shift <= 0.6; shift += 0.001)
    {
        const double e = rms(sim, ref, shift);
        if (!std::isnan(e) && e < best) { best = e; bestShift = shift; }
    }
    std::cout << "[ figures ] dam break: raw RMS " << raw << ", shifted RMS " << best << " at shift dT = " << bestShift
              << " (simulated front ahead by " << -bestShift << " in T)" << std::endl;
    for (const auto& r : ref)
        std::cout << "[ figures ]   T " << r.T << "  Z_ref " << r.Z << "  Z_sim " << interpolate(sim, r.T) << std::endl;
    EXPECT_LE(raw, 0.25);
    EXPECT_LE(best, 0.08);
}
