// ThreadTuner (src/solver): the OpenMP thread count chosen by measuring. Fed
// step times of a known shape, it must probe every candidate, keep the
// fastest, probe again after its hold and follow a change of the load; fixed
// counts must stay fixed; controlDict's `threads` is read or refused at its
// entry.
#include "solver/ThreadTuner.H"

#include "dictionary/Dictionary.H"
#include "error/error.H"

#include <gtest/gtest.h>

#include <omp.h>

#include <functional>
#include <string>

using namespace sphFoam;

namespace
{
//- Run `steps` steps of the tuner with a step time that depends on the count.
void drive(ThreadTuner& t, long steps, const std::function<double(int)>& secondsFor)
{
    for (long s = 0; s < steps; ++s)
    {
        t.beforeStep();
        EXPECT_EQ(omp_get_max_threads(), t.current());
        t.afterStep(secondsFor(t.current()));
    }
}

//- Steps until the tuner's count settles on `expected` for a whole hold.
long stepsHeldAt(ThreadTuner& t, long steps, const std::function<double(int)>& secondsFor, int expected)
{
    long at = 0;
    for (long s = 0; s < steps; ++s)
    {
        t.beforeStep();
        at += t.current() == expected;
        t.afterStep(secondsFor(t.current()));
    }
    return at;
}
} // namespace

TEST(ThreadTuner, keepsTheFastestCountAndFollowsTheLoad)
{
    const int before = omp_get_max_threads();
    ThreadTuner t(4, true);   // candidates 1, 2, 4
    ASSERT_TRUE(t.tuning());
    // Idle machine: 4 threads fastest. After the first probes (3 x 8 steps),
    // all but the re-probes run on 4.
    const auto idle = [](int n) { return 1e-3 / n; };
    drive(t, 3 * ThreadTuner::probeSteps, idle);
    const long on4 = stepsHeldAt(t, 1000, idle, 4);
    EXPECT_GE(on4, 1000 - 3 * 3 * ThreadTuner::probeSteps) << "the fastest count, less the re-probes";
    // A second job takes the cores: one thread is now the fastest. Within one
    // hold (at most longestHold steps) and a probe the tuner follows.
    const auto loaded = [](int n) { return n == 1 ? 1e-3 : 5e-3 * n; };
    drive(t, ThreadTuner::longestHold + 3 * ThreadTuner::probeSteps, loaded);
    const long on1 = stepsHeldAt(t, ThreadTuner::firstHold, loaded, 1);
    EXPECT_GE(on1, ThreadTuner::firstHold - 3 * ThreadTuner::probeSteps);
    omp_set_num_threads(before);
}

TEST(ThreadTuner, aMedianIgnoresOneSlowStep)
{
    const int before = omp_get_max_threads();
    ThreadTuner t(2, true);
    // Two threads are faster, but one of their probe steps (a reorder, a
    // write) takes 100 times as long: the median keeps 2.
    int twos = 0;
    for (int s = 0; s < 2 * ThreadTuner::probeSteps; ++s)
    {
        t.beforeStep();
        const bool slowOne = t.current() == 2 && twos++ == 3;
        t.afterStep(t.current() == 2 ? (slowOne ? 0.1 : 0.6e-3) : 1e-3);
    }
    t.beforeStep();
    EXPECT_EQ(t.current(), 2);
    omp_set_num_threads(before);
}

TEST(ThreadTuner, aFixedCountStays)
{
    const int before = omp_get_max_threads();
    ThreadTuner t(3, false);
    EXPECT_FALSE(t.tuning());
    drive(t, 50, [](int n) { return n == 1 ? 1e-4 : 1.0; });   // one thread far faster: ignored
    t.beforeStep();
    EXPECT_EQ(t.current(), 3);
    EXPECT_EQ(t.describe(), "3 thread(s)");
    omp_set_num_threads(before);
}

TEST(ThreadTuner, controlDictThreads)
{
    const auto dict = [](const std::string& entry) { return Dictionary::parse(entry, "system/controlDict"); };
    EXPECT_FALSE(ThreadTuner::fromControlDict(dict("threads 3;"), true).tuning());
    EXPECT_EQ(ThreadTuner::fromControlDict(dict("threads 3;"), true).current(), 3);
    // auto only where the back end's results are free of the count.
    EXPECT_FALSE(ThreadTuner::fromControlDict(dict("threads auto;"), false).tuning());
    if (omp_get_max_threads() > 1) EXPECT_TRUE(ThreadTuner::fromControlDict(dict("threads auto;"), true).tuning());
    for (const char* bad : {"threads 0;", "threads -2;", "threads two;", "threads 2.5;"})
    {
        try
        {
            ThreadTuner::fromControlDict(dict(std::string("\n") + bad), true);
            ADD_FAILURE() << bad << " was accepted";
        }
        catch (const FatalError& e)
        {
            const std::string m = e.what();
            EXPECT_NE(m.find("system/controlDict:2"), std::string::npos) << m;
            EXPECT_NE(m.find("threads"), std::string::npos) << m;
            EXPECT_NE(m.find("auto or a thread count"), std::string::npos) << m;
        }
    }
}
