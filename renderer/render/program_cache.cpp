#include "render/program_cache.h"

namespace lookbench::render {

GLuint ProgramCache::get(const ProgramVariant& variant)
{
    const std::uint64_t key = variant.packed();
    if (auto it = m_programs.find(key); it != m_programs.end())
        return it->second;
    const GLuint program = m_shaders.program(variant.stages(), variant.defines());
    m_programs.emplace(key, program);
    return program;
}

} // namespace lookbench::render
