// The time loop's writes on a host thread: the loop copies the state (the
// back end's download) and goes on stepping while the files are written. One
// write in flight at a time: the next write, a guard's emergency write and
// the end of the run wait for it. An error of the write (disk full, say)
// comes out of the next wait().
#pragma once

#include <future>
#include <utility>

namespace sphFoam
{
class AsyncWriter
{
public:
    AsyncWriter() = default;
    AsyncWriter(const AsyncWriter&) = delete;
    AsyncWriter& operator=(const AsyncWriter&) = delete;
    //- Waits for the write in flight (an error of it is dropped here: the
    //  loop ends through another exception already).
    ~AsyncWriter()
    {
        if (pending_.valid()) try { pending_.get(); } catch (...) {}
    }

    //- Run write() on a thread of its own, after the previous one.
    template<class F>
    void submit(F&& write)
    {
        wait();
        pending_ = std::async(std::launch::async, std::forward<F>(write));
    }

    //- The write in flight done (rethrows its error).
    void wait()
    {
        if (pending_.valid()) pending_.get();
    }

private:
    std::future<void> pending_;
};
} // namespace sphFoam
