#pragma once
// Loads GLSL from shaders/*.glsl (embedded in the binary at build time), resolves `#include "x.glsl"`
// with `#line` directives so compile errors name the real file and line, prepends `#version 450 core`
// and the permutation's `#define`s, and caches one linked program per (stages, defines) key.
// Nothing is compiled per draw: ask for a program once per key and keep the GLuint.

#include "gl/gl_objects.h"

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace lookbench {

// A shader permutation: macro name -> value ("1" for a flag). Ordered, so equal sets give equal keys.
using ShaderDefines = std::map<std::string, std::string>;

struct ShaderStage {
    GLenum type;      // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
    std::string path; // relative to shaders/, e.g. "ibl/irradiance_sh.comp.glsl"
};

struct ShaderError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class ShaderLibrary {
public:
    using SourceLoader = std::function<std::optional<std::string>(const std::string& path)>;

    // Default: the sources embedded at build time.
    ShaderLibrary();
    explicit ShaderLibrary(SourceLoader loader);

    struct Preprocessed {
        std::string text;                   // what is handed to glShaderSource
        std::vector<std::string> fileNames; // index = GLSL source-string number used in #line
    };
    // Throws ShaderError naming the file (and the including file and line) when an include is missing.
    Preprocessed preprocess(const std::string& path, const ShaderDefines& defines) const;

    // The linked program for these stages and defines, compiled on first use and cached after.
    // Throws ShaderError with the driver's log, file names substituted for source numbers.
    GLuint program(const std::vector<ShaderStage>& stages, const ShaderDefines& defines = {});
    GLuint compute(const std::string& path, const ShaderDefines& defines = {})
    {
        return program({{GL_COMPUTE_SHADER, path}}, defines);
    }

    // How many distinct programs were compiled: lets tests prove a feature left out compiles nothing.
    size_t compiledProgramCount() const { return m_programs.size(); }
    // Whether a program whose key contains `defineName` was ever built.
    bool anyProgramDefines(const std::string& defineName) const;
    // Total wall-clock milliseconds spent compiling and linking (for `lookbench bench`).
    double compileMilliseconds() const { return m_compileMs; }

    static std::string keyFor(const std::vector<ShaderStage>& stages, const ShaderDefines& defines);

private:
    void appendFile(const std::string& path, Preprocessed& out, std::vector<std::string>& stack,
                    const std::string& includedFrom, int includedAtLine) const;

    SourceLoader m_loader;
    std::unordered_map<std::string, gl::Program> m_programs;
    std::vector<ShaderDefines> m_defineSets;
    double m_compileMs = 0.0;
};

// The shader files embedded in the binary (path relative to shaders/ -> bytes).
std::optional<std::string> embeddedShader(const std::string& path);

} // namespace lookbench
