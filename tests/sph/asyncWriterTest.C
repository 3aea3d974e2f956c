// AsyncWriter (the time loop's writes on a host thread): writes run one at a
// time and in order, and a write's error comes out of the next wait.
#include "solver/AsyncWriter.H"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace sphFoam;

TEST(AsyncWriter, writesOneAtATimeInOrder)
{
    std::vector<int> done;
    {
        AsyncWriter w;
        for (int k = 0; k < 5; ++k)
            w.submit([&done, k] {
                // The earlier the write, the longer it takes: out of order if two overlapped.
                std::this_thread::sleep_for(std::chrono::milliseconds(5 * (5 - k)));
                done.push_back(k);
            });
        w.wait();
        EXPECT_EQ(done, (std::vector<int>{0, 1, 2, 3, 4}));
        w.wait();   // nothing in flight: returns
    }
}

TEST(AsyncWriter, aWritesErrorComesOutOfTheNextWait)
{
    AsyncWriter w;
    w.submit([] { throw std::runtime_error("disk full"); });
    EXPECT_THROW(
        {
            try { w.wait(); }
            catch (const std::runtime_error& e) { EXPECT_STREQ(e.what(), "disk full"); throw; }
        },
        std::runtime_error);
    // And the next submit waits for the one before (here: done, its error taken).
    bool ran = false;
    w.submit([&ran] { ran = true; });
    w.wait();
    EXPECT_TRUE(ran);
}

TEST(AsyncWriter, aFailedWriteStopsTheNextSubmit)
{
    AsyncWriter w;
    w.submit([] { throw std::runtime_error("cannot write 0.5"); });
    bool ran = false;
    EXPECT_THROW(w.submit([&ran] { ran = true; }), std::runtime_error);
    EXPECT_FALSE(ran);
}
