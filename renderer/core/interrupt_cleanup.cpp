#include "core/interrupt_cleanup.h"

#include <chrono>
#include <csignal>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <unistd.h>
#include <unordered_map>

namespace lookbench {
namespace fs = std::filesystem;

namespace {
std::mutex& registryMutex()
{
    static std::mutex m;
    return m;
}

// path -> how many live registrations (the same temporary name is never handed out twice, but a
// folder may be registered by nested writers).
std::unordered_map<std::string, int>& registry()
{
    static std::unordered_map<std::string, int> r;
    return r;
}

sigset_t interruptSignals()
{
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    return set;
}
} // namespace

CleanupOnInterrupt::CleanupOnInterrupt(fs::path path) : m_path(std::move(path))
{
    std::lock_guard lock(registryMutex());
    ++registry()[m_path.string()];
}

CleanupOnInterrupt::~CleanupOnInterrupt()
{
    std::lock_guard lock(registryMutex());
    auto it = registry().find(m_path.string());
    if (it != registry().end() && --it->second <= 0)
        registry().erase(it);
}

namespace {
// With the registry locked: a writer that registered before the lock may still create a file in a
// folder being removed (remove_all then fails, the folder not empty), so each path is tried again
// until it is gone. New writers wait at their registration.
void removeRegisteredLocked()
{
    for (int attempt = 0; attempt < 100; ++attempt) {
        bool left = false;
        for (const auto& [path, count] : registry()) {
            std::error_code ec;
            fs::remove_all(path, ec);
            left = left || fs::exists(path, ec);
        }
        if (!left)
            return;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}
} // namespace

void removeRegisteredForInterrupt()
{
    std::lock_guard lock(registryMutex());
    removeRegisteredLocked();
}

void installInterruptCleanup()
{
    static std::once_flag once;
    std::call_once(once, [] {
        const sigset_t set = interruptSignals();
        pthread_sigmask(SIG_BLOCK, &set, nullptr);
        std::thread([set] {
            int signal = 0;
            if (sigwait(&set, &signal) != 0)
                return;
            // The registry stays locked until the process ends: no writer registers (and so creates)
            // a file after its folder is gone.
            registryMutex().lock();
            removeRegisteredLocked();
            // End as the signal would have: default action, unblocked, raised again.
            std::signal(signal, SIG_DFL);
            sigset_t one;
            sigemptyset(&one);
            sigaddset(&one, signal);
            pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
            raise(signal);
            _exit(128 + signal);
        }).detach();
    });
}

} // namespace lookbench
