#pragma once

namespace lookbench {

// In debug builds (LOOKBENCH_GL_DEBUG), routes KHR_debug messages of the current context to stderr,
// with the message's source, type and severity. In release builds it does nothing.
void enableGlDebugOutput();

} // namespace lookbench
