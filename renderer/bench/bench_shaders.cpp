#include "bench/bench_shaders.h"

namespace lookbench {
namespace embedded {
std::optional<std::string_view> benchShaderSource(std::string_view path);
}

ShaderLibrary::SourceLoader benchShaderLoader()
{
    return [](const std::string& path) -> std::optional<std::string> {
        if (auto bytes = embedded::benchShaderSource(path))
            return std::string(*bytes);
        return embeddedShader(path);
    };
}

} // namespace lookbench
