#pragma once
// The display pass: draws a scene-linear HDR texture to a framebuffer through exposure, a tonemapper
// and a display encoding (or an OCIO display/view), whole or as several panes of one texture.
// One program per tonemapper (#define TONEMAP_<NAME>) and one per OCIO processor, built on first use
// and cached; exposure, white point, gamma, encoding and view are uniforms, so a slider move compiles
// nothing. Each tonemapper also gets, built with it, a branch-free program for the default case
// (image view, sRGB encoding, texture and target of one size), because a software GPU executes
// every side of a uniform branch (measured: docs/performance.md).

#include "core/display_settings.h"
#include "display/ocio_config.h"
#include "display/ocio_gpu.h"
#include "gl/gl_objects.h"
#include "gl/shader_library.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lookbench {

// The TONEMAP_* define that selects `t` in display/tonemap.glsl (also for programs outside this
// pass that fold the display in: see SceneRenderer's direct display).
const char* tonemapperDefine(Tonemapper t);

class DisplayPass {
public:
    explicit DisplayPass(ShaderLibrary& shaders);
    ~DisplayPass();
    DisplayPass(const DisplayPass&) = delete;
    DisplayPass& operator=(const DisplayPass&) = delete;

    // The config OCIO settings refer to. Without one, the first OCIO draw loads OcioConfig::startup().
    // Changing it drops the cached OCIO transforms (their programs stay cached until destruction).
    void setOcioConfig(std::shared_ptr<const OcioConfig> config);
    std::shared_ptr<const OcioConfig> ocioConfig() const { return m_config; }

    // Builds what `settings` needs (its program, its OCIO transform) now. Returns "" or the error,
    // e.g. an OCIO display/view missing from the config or a shader compile log. draw() with settings
    // that fail here shows the image with sRGB encoding instead and records the error in lastError().
    std::string prepare(const DisplaySettings& settings);
    const std::string& lastError() const { return m_lastError; }
    // Programs built for OCIO processors (one per display/view/look): lets tests prove an exposure or
    // gamma change compiles nothing.
    size_t ocioProgramCount() const { return m_ocioShaders->compiledProgramCount(); }

    // Draws hdrTexture (GL_TEXTURE_2D, RGBA16F/32F scene-linear, texel (0,0) = bottom-left as GL
    // renders) into the whole targetFramebuffer of size targetWidth x targetHeight with `settings`.
    // The texture is stretched over the target (nearest texel when the sizes match, bilinear if not).
    void draw(GLuint hdrTexture, GLuint targetFramebuffer, int targetWidth, int targetHeight,
              const DisplaySettings& settings);
    // Several panes from one HDR texture (see DisplayPane: each pane is a window onto the same image,
    // wipePanes() / quadPanes() make the usual layouts). Target pixels outside every pane are left as they were.
    void drawPanes(GLuint hdrTexture, GLuint targetFramebuffer, int targetWidth, int targetHeight,
                   const std::vector<DisplayPane>& panes);

    // Settings the branch-free program serves (image view, sRGB encoding; the sizes must match too):
    // exposure, tonemapper and sRGB encoding and nothing else.
    static bool isFastPath(const DisplaySettings& settings);

    // Texture units the pass uses: 0 for the HDR image, kFirstOcioUnit.. for OCIO's LUTs.
    static constexpr GLuint kFirstOcioUnit = 1;

private:
    struct OcioEntry {
        std::unique_ptr<OcioGpuTransform> transform;
        GLuint program = 0;
        std::string error; // why transform is null
    };
    // nullptr after recording why in m_lastError.
    OcioEntry* ocioEntry(const DisplaySettings& settings);
    // fastPath: the DISPLAY_FAST_PATH program (see the file comment). Both programs of `t` are built
    // on the first call for either, so switching view or encoding later compiles nothing.
    GLuint builtinProgram(Tonemapper t, bool fastPath = false);
    // Draws one full-viewport triangle (clipped by the caller's scissor); errors go to m_lastError.
    void drawOne(const DisplaySettings& settings, int targetWidth, int targetHeight, bool sameSize);

    ShaderLibrary& m_shaders;
    // OCIO's generated GLSL is not a file in shaders/: a library of our own serves it under
    // display/ocio_generated.glsl while its program is built, and the embedded files otherwise.
    std::string m_ocioSourceBeingBuilt;
    std::unique_ptr<ShaderLibrary> m_ocioShaders;
    std::shared_ptr<const OcioConfig> m_config;
    std::map<std::string, OcioEntry> m_ocio;
    int m_ocioProgramCounter = 0;
    gl::VertexArray m_emptyVao;
    gl::Sampler m_nearest;
    gl::Sampler m_bilinear;
    std::string m_lastError;
};

} // namespace lookbench
