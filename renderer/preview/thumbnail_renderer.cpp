#include "preview/thumbnail_renderer.h"

#include "core/data_paths.h"
#include "gl/gl_objects.h"
#include "render/offscreen_frame.h"
#include "image/hdr_image.h"

#include <algorithm>
#include <cmath>
#include <exception>

namespace lookbench {
namespace {

constexpr int kMinSize = 8, kMaxSize = 2048;

std::string materialLabel(const MaterialDocument& document)
{
    return document.sourcePath.empty() ? "material \"" + document.material.name + "\"" : document.sourcePath.string();
}

bool setError(std::string* error, const std::string& message)
{
    if (error)
        *error = message;
    return false;
}

} // namespace

std::vector<std::uint8_t> ThumbnailImage::rgb8() const
{
    std::vector<std::uint8_t> out(rgb.size());
    for (size_t i = 0; i < rgb.size(); ++i) {
        const float v = std::isfinite(rgb[i]) ? std::clamp(rgb[i], 0.0f, 1.0f) : 0.0f;
        out[i] = std::uint8_t(std::lround(v * 255.0f));
    }
    return out;
}

std::optional<ThumbnailImage> renderThumbnail(SceneRenderer& renderer, const MaterialDocument& document, int size,
                                              std::string* error, const ThumbnailRig& rig)
{
    const std::string label = materialLabel(document);
    if (size < kMinSize || size > kMaxSize) {
        setError(error, label + ": thumbnail size " + std::to_string(size) + " is outside " +
                            std::to_string(kMinSize) + ".." + std::to_string(kMaxSize));
        return std::nullopt;
    }
    const std::vector<MissingTexture> missing = findMissingTextures(document.material);
    if (!missing.empty()) {
        setError(error, label + ": " + describeMissingTexture(missing.front()));
        return std::nullopt;
    }

    render::OffscreenFrame frame(size, size);
    renderer.render(thumbnailScene(rig, document.material), frame.target());
    const std::vector<std::string> problems = renderer.takeTextureErrors();
    if (!problems.empty()) {
        setError(error, label + ": " + problems.front());
        return std::nullopt;
    }

    std::vector<float> rgb = frame.readRgb();
    if (const GLenum glError = glGetError(); glError != GL_NO_ERROR) {
        setError(error, label + ": GL error " + std::to_string(glError) + " while rendering the thumbnail");
        return std::nullopt;
    }
    ThumbnailImage image;
    image.size = size;
    image.rgb = std::move(rgb);
    return image;
}

std::unique_ptr<ThumbnailStudio> ThumbnailStudio::create(std::string* error, const ThumbnailRig& rig)
{
    std::string path;
    try {
        path = std::filesystem::path(rig.hdri).is_absolute() ? rig.hdri : dataFile(rig.hdri).string();
    } catch (const std::exception& e) {
        setError(error, e.what());
        return nullptr;
    }
    HdrLoadReport report;
    std::string message;
    const std::optional<HdrImage> hdri = loadHdri(path, &report, &message);
    if (!hdri) {
        setError(error, message);
        return nullptr;
    }
    if (const std::string bad = validateBakeSettings(rig.bake); !bad.empty()) {
        setError(error, "thumbnail rig: " + bad);
        return nullptr;
    }
    std::unique_ptr<ThumbnailStudio> studio(new ThumbnailStudio(new ShaderLibrary, rig));
    studio->m_hdriPath = path;
    try {
        IblBaker baker(*studio->m_shaders);
        auto environment = std::make_shared<EnvironmentMaps>(baker.bake(*hdri, rig.bake));
        studio->m_renderer = std::make_unique<SceneRenderer>(*studio->m_shaders);
        studio->m_renderer->setEnvironment(std::move(environment));
    } catch (const std::exception& e) {
        setError(error, path + ": " + e.what());
        return nullptr;
    }
    return studio;
}

ThumbnailStudio::~ThumbnailStudio() = default;

std::optional<ThumbnailImage> ThumbnailStudio::render(const MaterialDocument& document, int size, std::string* error)
{
    try {
        return renderThumbnail(*m_renderer, document, size, error, m_rig);
    } catch (const std::exception& e) { // shader compile errors (ShaderError) carry the log
        setError(error, materialLabel(document) + ": " + e.what());
        return std::nullopt;
    }
}

std::optional<ThumbnailImage> ThumbnailStudio::renderFile(const std::string& jsonPath, int size, std::string* error)
{
    std::string message;
    const std::optional<MaterialDocument> document = loadMaterial(jsonPath, &message);
    if (!document) {
        setError(error, message);
        return std::nullopt;
    }
    return render(*document, size, error);
}

} // namespace lookbench
