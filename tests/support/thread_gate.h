#pragma once
// A one-shot gate a worker thread waits at, for tests that hold a background job while they check
// what the UI thread does meanwhile. The wait gives up after a minute, so a caller that waits for
// the held job fails its check instead of deadlocking.

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace lookbench::test {

struct ThreadGate {
    std::mutex mutex;
    std::condition_variable changed;
    bool open = false, reached = false;

    // On the worker: says it got here, then waits until released (60 s at most).
    void waitOpen()
    {
        std::unique_lock lock(mutex);
        reached = true;
        changed.notify_all();
        changed.wait_for(lock, std::chrono::seconds(60), [this] { return open; });
    }
    bool hasBeenReached()
    {
        std::lock_guard lock(mutex);
        return reached;
    }
    void release()
    {
        std::lock_guard lock(mutex);
        open = true;
        changed.notify_all();
    }
};

} // namespace lookbench::test
