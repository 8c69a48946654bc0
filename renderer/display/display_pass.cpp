#include "display/display_pass.h"

#include "gl/full_screen_pass.h"
#include "math/tonemap.h"

#include <algorithm>
#include <cmath>

namespace lookbench {
namespace {
const std::vector<ShaderStage>& displayStages()
{
    static const std::vector<ShaderStage> stages = {{GL_VERTEX_SHADER, "display/fullscreen.vert.glsl"},
                                                    {GL_FRAGMENT_SHADER, "display/display.frag.glsl"}};
    return stages;
}
const std::vector<ShaderStage>& ocioStages()
{
    static const std::vector<ShaderStage> stages = {{GL_VERTEX_SHADER, "display/fullscreen.vert.glsl"},
                                                    {GL_FRAGMENT_SHADER, "display/display_ocio.frag.glsl"}};
    return stages;
}

// Uniform locations, fixed by layout(location = N) in shaders/display/display_io.glsl.
enum : GLint {
    kTargetSize = 0,
    kExposureScale = 1,
    kWhitePoint = 2,
    kEncoding = 3,
    kGamma = 4,
    kDisplayView = 5,
    kEncode = 6,
};

std::string ocioKey(const DisplaySettings& s)
{
    return s.ocioDisplay + '\x1f' + s.ocioView + '\x1f' + s.ocioLook;
}

// The first pixel column (or row) whose centre lies at or right of `fraction` of `size`.
int paneEdge(float fraction, int size)
{
    if (!(fraction > 0.0f))
        return 0;
    return std::clamp(int(std::ceil(double(fraction) * size - 0.5)), 0, size);
}
} // namespace

DisplayPass::DisplayPass(ShaderLibrary& shaders)
    : m_shaders(shaders), m_emptyVao(gl::createVertexArray()), m_nearest(gl::createSampler()),
      m_bilinear(gl::createSampler())
{
    m_ocioShaders = std::make_unique<ShaderLibrary>([this](const std::string& path) -> std::optional<std::string> {
        if (path == "display/ocio_generated.glsl")
            return m_ocioSourceBeingBuilt;
        return embeddedShader(path);
    });
    for (const auto& [sampler, filter] : {std::pair{m_nearest.id(), GL_NEAREST}, std::pair{m_bilinear.id(), GL_LINEAR}}) {
        glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, filter);
        glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, filter);
        glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
}

DisplayPass::~DisplayPass() = default;

const char* tonemapperDefine(Tonemapper t)
{
    switch (t) {
    case Tonemapper::Linear: return "TONEMAP_LINEAR";
    case Tonemapper::Reinhard: return "TONEMAP_REINHARD";
    case Tonemapper::ReinhardExtended: return "TONEMAP_REINHARD_EXTENDED";
    case Tonemapper::AcesNarkowicz: return "TONEMAP_ACES_NARKOWICZ";
    case Tonemapper::AcesNarkowiczPreExposed: return "TONEMAP_ACES_NARKOWICZ_PRE_EXPOSED";
    case Tonemapper::AcesHill: return "TONEMAP_ACES_HILL";
    case Tonemapper::PbrNeutral: return "TONEMAP_PBR_NEUTRAL";
    case Tonemapper::AgX: return "TONEMAP_AGX";
    case Tonemapper::Hable: return "TONEMAP_HABLE";
    }
    return "TONEMAP_LINEAR";
}

bool DisplayPass::isFastPath(const DisplaySettings& s)
{
    return s.view == DisplayView::Image && s.encoding == DisplayEncoding::Srgb && s.encode;
}

void DisplayPass::setOcioConfig(std::shared_ptr<const OcioConfig> config)
{
    if (config == m_config)
        return;
    m_config = std::move(config);
    m_ocio.clear();
}

GLuint DisplayPass::builtinProgram(Tonemapper t, bool fastPath)
{
    const GLuint general = m_shaders.program(displayStages(), {{tonemapperDefine(t), "1"}});
    const GLuint fast = m_shaders.program(displayStages(), {{tonemapperDefine(t), "1"}, {"DISPLAY_FAST_PATH", "1"}});
    return fastPath ? fast : general;
}

DisplayPass::OcioEntry* DisplayPass::ocioEntry(const DisplaySettings& s)
{
    if (!m_config) {
        std::string error;
        m_config = OcioConfig::startup(&error);
        if (!m_config) {
            m_lastError = error;
            return nullptr;
        }
    }
    const std::string key = ocioKey(s);
    if (auto it = m_ocio.find(key); it != m_ocio.end()) {
        if (!it->second.transform) {
            m_lastError = it->second.error;
            return nullptr;
        }
        return &it->second;
    }
    // Failures are cached too, so a bad view is not rebuilt on every frame.
    OcioEntry& entry = m_ocio[key];
    auto transform = OcioGpuTransform::create(*m_config, s.ocioDisplay, s.ocioView, s.ocioLook, &entry.error);
    if (!transform) {
        m_lastError = entry.error;
        return nullptr;
    }
    m_ocioSourceBeingBuilt = transform->shaderText();
    try {
        // A distinct define per processor gives each its own cache key in the OCIO library.
        entry.program = m_ocioShaders->program(
            ocioStages(), {{"USE_OCIO", "1"}, {"OCIO_PROCESSOR", std::to_string(++m_ocioProgramCounter)}});
    } catch (const ShaderError& e) {
        m_ocioSourceBeingBuilt.clear();
        entry.error = m_config->source() + ": " + s.ocioDisplay + " / " + s.ocioView + ": " + e.what();
        m_lastError = entry.error;
        return nullptr;
    }
    m_ocioSourceBeingBuilt.clear();
    transform->attachProgram(entry.program);
    entry.transform = std::move(transform);
    return &entry;
}

std::string DisplayPass::prepare(const DisplaySettings& settings)
{
    m_lastError.clear();
    if (settings.encoding == DisplayEncoding::Ocio) {
        if (!ocioEntry(settings))
            return m_lastError;
        return {};
    }
    try {
        builtinProgram(settings.tonemapper);
    } catch (const ShaderError& e) {
        m_lastError = e.what();
    }
    return m_lastError;
}

void DisplayPass::drawOne(const DisplaySettings& requested, int targetWidth, int targetHeight, bool sameSize)
{
    DisplaySettings s = requested;
    GLuint program = 0;
    OcioGpuTransform* ocio = nullptr;
    if (s.encoding == DisplayEncoding::Ocio) {
        if (OcioEntry* entry = ocioEntry(s)) {
            program = entry->program;
            ocio = entry->transform.get();
        } else {
            s.encoding = DisplayEncoding::Srgb; // shown, not black; m_lastError says why
        }
    }
    if (!program)
        program = builtinProgram(s.tonemapper, sameSize && isFastPath(s));

    glProgramUniform2f(program, kTargetSize, float(targetWidth), float(targetHeight));
    glProgramUniform1f(program, kExposureScale, ocio ? 1.0f : tonemap::exposureScale(s.exposureEV));
    glProgramUniform1f(program, kWhitePoint, s.whitePoint);
    glProgramUniform1i(program, kEncoding, s.encoding == DisplayEncoding::Gamma ? 2 : 1);
    glProgramUniform1f(program, kGamma, s.gamma);
    glProgramUniform1i(program, kDisplayView, int(s.view));
    glProgramUniform1i(program, kEncode, s.encode ? 1 : 0);
    if (ocio)
        ocio->bind(s.exposureEV, s.ocioGamma, kFirstOcioUnit);
    glUseProgram(program);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void DisplayPass::draw(GLuint hdrTexture, GLuint targetFramebuffer, int targetWidth, int targetHeight,
                       const DisplaySettings& settings)
{
    drawPanes(hdrTexture, targetFramebuffer, targetWidth, targetHeight, {DisplayPane{0.0f, 1.0f, 0.0f, 1.0f, settings}});
}

void DisplayPass::drawPanes(GLuint hdrTexture, GLuint targetFramebuffer, int targetWidth, int targetHeight,
                            const std::vector<DisplayPane>& panes)
{
    m_lastError.clear();
    if (targetWidth <= 0 || targetHeight <= 0)
        return;
    if (hdrTexture == 0 || !glIsTexture(hdrTexture)) {
        m_lastError = "display pass: no HDR texture to draw (name " + std::to_string(hdrTexture) + ")";
        return;
    }
    GLint textureWidth = 0, textureHeight = 0, textureTarget = 0;
    glGetTextureParameteriv(hdrTexture, GL_TEXTURE_TARGET, &textureTarget);
    if (textureTarget != GL_TEXTURE_2D) {
        m_lastError = "display pass: the HDR texture (name " + std::to_string(hdrTexture) +
                      ") is not a 2D texture; a multisampled one must be resolved first";
        return;
    }
    glGetTextureLevelParameteriv(hdrTexture, 0, GL_TEXTURE_WIDTH, &textureWidth);
    glGetTextureLevelParameteriv(hdrTexture, 0, GL_TEXTURE_HEIGHT, &textureHeight);
    const bool sameSize = textureWidth == targetWidth && textureHeight == targetHeight;

    gl::beginFullScreenPass(targetFramebuffer, targetWidth, targetHeight);
    glEnable(GL_SCISSOR_TEST);
    glBindVertexArray(m_emptyVao.id());
    glBindTextureUnit(0, hdrTexture);
    glBindSampler(0, sameSize ? m_nearest.id() : m_bilinear.id());

    for (const DisplayPane& pane : panes) {
        const int x0 = paneEdge(pane.x0, targetWidth), x1 = paneEdge(pane.x1, targetWidth);
        const int y0 = paneEdge(pane.y0, targetHeight), y1 = paneEdge(pane.y1, targetHeight);
        if (x1 <= x0 || y1 <= y0)
            continue;
        glScissor(x0, y0, x1 - x0, y1 - y0);
        drawOne(pane.settings, targetWidth, targetHeight, sameSize);
    }

    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glBindSampler(0, 0);
    glBindVertexArray(0);
    glUseProgram(0);
}

} // namespace lookbench
