// Parallel runs (issue "Parallel runs on MPI", Done-when 1): decomposePar ->
// mpirun -np 2 sphFoam -parallel -> reconstructPar gives the serial result
// within float tolerance, on the dam break (ranks split along x while the surge
// crosses the cut) and on the periodic friction channel (particles migrate
// across the cut and the periodic seam, ghosts across both). The ranks sum
// their neighbours in another order than the serial run: differences start at
// float round-off and grow with the flow's sensitivity (the channel, with
// alpha = 0.0025 and no density diffusion, much more than the dam break). The
// yardstick is measured in the same test: the serial run on 2 OpenMP threads,
// which also only changes the summation order, against the serial run on 1;
// the parallel run must stay within 4 times that spread (and 1e-4 dx, 1e-4
// max|U| where the spread is smaller still).
#include "CaseRunner.H"

#include "dictionary/Dictionary.H"
#include "timeFolders/TimeFolderReader.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <unordered_map>

using namespace sphFoam;

namespace
{
struct Difference
{
    std::size_t serial = 0, parallel = 0, missing = 0;
    double maxDx = 0;       //!< max |x_par - x_ser| (m)
    double maxDU = 0;       //!< max |U_par - U_ser| (m/s)
    double maxU = 0;        //!< max |U_ser|
};

Difference compare(const std::filesystem::path& serialCase, const std::filesystem::path& parallelCase,
                   const std::string& time)
{
    const io::FieldSet s = io::readCloud(serialCase, time, "fluid");
    const io::FieldSet p = io::readCloud(parallelCase, time, "fluid");
    Difference d;
    d.serial = s.positions.size();
    d.parallel = p.positions.size();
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

//- serial (1 thread), serial2 (2 threads), parallel (2 ranks) at the same time.
void expectSameRun(const test::CaseRunner& serial, const test::CaseRunner& serial2, const test::CaseRunner& parallel,
                   const std::string& time, const char* what)
{
    const double dx = Dictionary::read(serial.dir() / "constant/domain").get<double>("dx");
    const Difference spread = compare(serial.dir(), serial2.dir(), time);
    const Difference d = compare(serial.dir(), parallel.dir(), time);
    const double dxBound = std::max(4 * spread.maxDx / dx, 1e-4), dUBound = std::max(4 * spread.maxDU / d.maxU, 1e-4);
    std::cout << "[ figures ] " << what << " at t = " << time << ": " << d.parallel << " particles (serial " << d.serial
              << "); 2 ranks against serial: max |dx| = " << d.maxDx / dx << " dx, max |dU| = " << d.maxDU / d.maxU
              << " of max |U| (" << d.maxU << " m/s); serial on 2 threads against 1: " << spread.maxDx / dx << " dx, "
              << spread.maxDU / d.maxU << std::endl;
    EXPECT_EQ(d.parallel, d.serial);
    EXPECT_EQ(d.missing, 0u);
    EXPECT_LE(d.maxDx / dx, dxBound);
    EXPECT_LE(d.maxDU / d.maxU, dUBound);
}

int runSerial(const test::CaseRunner& c, const char* threads, const std::string& args)
{
    setenv("OMP_NUM_THREADS", threads, 1);
    const int rc = c.run("sphFoam", args);
    setenv("OMP_NUM_THREADS", "1", 1);
    return rc;
}

//- The serial runs on 1 and 2 threads and the 2-rank run of a tutorial to
//  endTime (pre: the applications before sphFoam), compared at endTime.
void serialAgainstTwoRanks(const std::string& tutorial, const std::string& name, const std::string& endTime,
                           const std::vector<std::string>& pre, const std::string& serialArgs)
{
    test::CaseRunner serial(tutorial, name + "Serial");
    test::CaseRunner serial2(tutorial, name + "Serial2");
    test::CaseRunner parallel(tutorial, name);
    for (const auto* c : {&serial, &serial2, &parallel})
    {
        c->setEntry("system/controlDict", "endTime", endTime);
        c->setEntry("system/controlDict", "writeInterval", endTime);
        c->setEntry("system/sphSchemes", "integrator", "tvdRK3");   // verlet is not offered in parallel yet
        for (const auto& app : pre) ASSERT_EQ(c->run(app), 0) << c->logTail(app);
    }
    ASSERT_EQ(runSerial(serial, "1", serialArgs), 0) << serial.logTail("sphFoam");
    ASSERT_EQ(runSerial(serial2, "2", serialArgs), 0) << serial2.logTail("sphFoam");
    ASSERT_EQ(parallel.run("decomposePar"), 0) << parallel.logTail("decomposePar");
    ASSERT_EQ(parallel.runParallel("sphFoam", 2), 0) << parallel.logTail("sphFoam-parallel", 40);
    ASSERT_EQ(parallel.run("reconstructPar"), 0) << parallel.logTail("reconstructPar");
    expectSameRun(serial, serial2, parallel, endTime, name.c_str());
}
} // namespace

TEST(ParallelRun, damBreakOnTwoRanksEqualsSerial)
{
    serialAgainstTwoRanks("damBreak/damBreak2D", "parallelDamBreak", "0.1", {"blockParticles"}, "-backend cpu");
}

TEST(ParallelRun, periodicChannelOnTwoRanksEqualsSerial)
{
    serialAgainstTwoRanks("openChannel/periodicChannel2D", "parallelChannel", "1", {"channelDesign", "blockParticles"},
                          "-backend cpu -noFunctionObjects");
}
