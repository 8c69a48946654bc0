#pragma once
// Files and folders that must not outlive an interrupted write: the temporary file of an atomic save,
// a bake's staging folder. installInterruptCleanup(), called first thing in main() before any thread
// starts, blocks SIGINT, SIGTERM and SIGHUP in every thread and waits for them on a thread of its
// own; that thread removes whatever is registered at that moment (in an ordinary context, not a
// signal handler), keeping the registry locked so that no writer starts a new file, and then ends the
// process as the signal would have.

#include <filesystem>

namespace lookbench {

void installInterruptCleanup();

// Registers `path` (a file, or a folder removed with its contents) for removal on an interrupt, for
// as long as the object lives. Removing the path itself on success is the owner's job.
class CleanupOnInterrupt {
public:
    explicit CleanupOnInterrupt(std::filesystem::path path);
    ~CleanupOnInterrupt();
    CleanupOnInterrupt(const CleanupOnInterrupt&) = delete;
    CleanupOnInterrupt& operator=(const CleanupOnInterrupt&) = delete;

private:
    std::filesystem::path m_path;
};

// Removes every registered path now, as an interrupt would (exposed for tests).
void removeRegisteredForInterrupt();

} // namespace lookbench
