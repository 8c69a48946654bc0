#pragma once
// The scene renderer's programs by ProgramVariant::packed(): each is built once, on first use.

#include "gl/shader_library.h"
#include "render/program_variant.h"

#include <cstdint>
#include <unordered_map>

namespace lookbench::render {

class ProgramCache {
public:
    explicit ProgramCache(ShaderLibrary& shaders) : m_shaders(shaders) {}
    GLuint get(const ProgramVariant& variant);
    ShaderLibrary& shaders() { return m_shaders; }

private:
    ShaderLibrary& m_shaders;
    std::unordered_map<std::uint64_t, GLuint> m_programs;
};

} // namespace lookbench::render
