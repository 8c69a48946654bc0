#include "gl/shader_library.h"

#include <algorithm>
#include <chrono>
#include <regex>
#include <sstream>

namespace lookbench {
namespace embedded {
std::optional<std::string_view> shaderSource(std::string_view path);
}

std::optional<std::string> embeddedShader(const std::string& path)
{
    if (auto bytes = embedded::shaderSource(path))
        return std::string(*bytes);
    return std::nullopt;
}

ShaderLibrary::ShaderLibrary() : m_loader(embeddedShader) {}
ShaderLibrary::ShaderLibrary(SourceLoader loader) : m_loader(std::move(loader)) {}

namespace {
// "ibl/../common/x.glsl" -> "common/x.glsl": the embedded table is keyed by normalised paths.
std::string normalisePath(const std::string& path)
{
    std::vector<std::string> parts;
    std::istringstream in(path);
    std::string part;
    while (std::getline(in, part, '/')) {
        if (part.empty() || part == ".")
            continue;
        if (part == ".." && !parts.empty() && parts.back() != "..")
            parts.pop_back();
        else
            parts.push_back(part);
    }
    std::string out;
    for (const auto& p : parts)
        out += (out.empty() ? "" : "/") + p;
    return out;
}

std::string directoryOf(const std::string& path)
{
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// Replaces GLSL source-string numbers in a driver log by file names. Mesa writes "0:12(5): error",
// NVIDIA "0(12) : error"; both start with the number.
std::string annotateLog(const std::string& log, const std::vector<std::string>& files)
{
    static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\))");
    static const std::regex nvidia(R"(^(\d+)\((\d+)\))");
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        std::smatch m;
        auto fileName = [&](const std::string& index) {
            const size_t i = std::stoul(index);
            return i < files.size() ? files[i] : "source " + index;
        };
        if (std::regex_search(line, m, mesa))
            line = fileName(m[1]) + ":" + m[2].str() + ":" + m[3].str() + m.suffix().str();
        else if (std::regex_search(line, m, nvidia))
            line = fileName(m[1]) + ":" + m[2].str() + m.suffix().str();
        out += line + "\n";
    }
    return out;
}
} // namespace

void ShaderLibrary::appendFile(const std::string& path, Preprocessed& out, std::vector<std::string>& stack,
                               const std::string& includedFrom, int includedAtLine) const
{
    if (std::find(stack.begin(), stack.end(), path) != stack.end())
        throw ShaderError(includedFrom + ":" + std::to_string(includedAtLine) + ": recursive #include of " + path);
    // Every file is included once per program, like #pragma once: shared pieces can include their needs.
    if (std::find(out.fileNames.begin(), out.fileNames.end(), path) != out.fileNames.end())
        return;
    const auto source = m_loader(path);
    if (!source) {
        if (includedFrom.empty())
            throw ShaderError("shader file not found: " + path);
        throw ShaderError(includedFrom + ":" + std::to_string(includedAtLine) + ": #include file not found: " + path);
    }
    const int index = int(out.fileNames.size());
    out.fileNames.push_back(path);
    stack.push_back(path);
    out.text += "#line 1 " + std::to_string(index) + "\n";
    std::istringstream in(*source);
    std::string line;
    int lineNumber = 0;
    static const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    while (std::getline(in, line)) {
        ++lineNumber;
        std::smatch m;
        if (std::regex_match(line, m, include)) {
            std::string target = m[1];
            // Paths are relative to the including file's folder, else to shaders/.
            const std::string local = normalisePath(directoryOf(path) + target);
            if (m_loader(local))
                target = local;
            appendFile(target, out, stack, path, lineNumber);
            out.text += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(index) + "\n";
        } else {
            out.text += line + "\n";
        }
    }
    stack.pop_back();
}

ShaderLibrary::Preprocessed ShaderLibrary::preprocess(const std::string& path, const ShaderDefines& defines) const
{
    Preprocessed out;
    out.text = "#version 450 core\n";
    for (const auto& [name, value] : defines)
        out.text += "#define " + name + " " + value + "\n";
    std::vector<std::string> stack;
    appendFile(path, out, stack, {}, 0);
    return out;
}

std::string ShaderLibrary::keyFor(const std::vector<ShaderStage>& stages, const ShaderDefines& defines)
{
    std::string key;
    for (const auto& s : stages)
        key += std::to_string(s.type) + ":" + s.path + ";";
    key += "|";
    for (const auto& [name, value] : defines)
        key += name + "=" + value + ";";
    return key;
}

bool ShaderLibrary::anyProgramDefines(const std::string& defineName) const
{
    return std::any_of(m_defineSets.begin(), m_defineSets.end(),
                       [&](const ShaderDefines& d) { return d.count(defineName) != 0; });
}

GLuint ShaderLibrary::program(const std::vector<ShaderStage>& stages, const ShaderDefines& defines)
{
    const std::string key = keyFor(stages, defines);
    if (auto it = m_programs.find(key); it != m_programs.end())
        return it->second.id();

    const auto start = std::chrono::steady_clock::now();
    gl::Program program(glCreateProgram());
    std::vector<gl::Shader> shaders;
    for (const auto& stage : stages) {
        const Preprocessed pre = preprocess(stage.path, defines);
        gl::Shader shader(glCreateShader(stage.type));
        const char* text = pre.text.c_str();
        glShaderSource(shader.id(), 1, &text, nullptr);
        glCompileShader(shader.id());
        GLint ok = 0;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
        if (!ok) {
            GLint length = 0;
            glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
            std::string log(size_t(std::max(length, 1)), '\0');
            glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
            throw ShaderError("compiling " + stage.path + " failed:\n" + annotateLog(log.c_str(), pre.fileNames));
        }
        glAttachShader(program.id(), shader.id());
        shaders.push_back(std::move(shader));
    }
    glLinkProgram(program.id());
    GLint ok = 0;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(size_t(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program.id(), length, nullptr, log.data());
        throw ShaderError("linking " + key + " failed:\n" + log);
    }
    for (auto& s : shaders)
        glDetachShader(program.id(), s.id());
    m_compileMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const GLuint id = program.id();
    m_programs.emplace(key, std::move(program));
    m_defineSets.push_back(defines);
    return id;
}

} // namespace lookbench
