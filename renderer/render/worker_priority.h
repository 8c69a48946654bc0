#pragma once
// Background work's threads run at a lower OS priority (Linux nice +10), so that the UI thread and the
// GL driver's threads win the cores while they share them. Linux keeps a nice value per thread, and
// threads inherit it: a worker's helpers get it too.

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace lookbench::render {

inline void lowerThisThreadsPriority()
{
#ifdef __linux__
    setpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid)), 10);
#endif
}

} // namespace lookbench::render
