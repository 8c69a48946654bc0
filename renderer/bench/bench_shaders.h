#pragma once
// The bench's own shaders (shaders/bench/: the tutorial pipeline it measures against) are embedded in
// lookbench_bench, not in the renderer. A library built with this loader finds them and every
// renderer shader.

#include "gl/shader_library.h"

namespace lookbench {

ShaderLibrary::SourceLoader benchShaderLoader();

} // namespace lookbench
