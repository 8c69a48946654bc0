#pragma once
// Renders preset thumbnails under the ThumbnailRig. Needs a current GL 4.5 context (the CLI's and
// the tests' HeadlessContext, or one the editor makes on its thumbnail worker thread) for the whole
// life of a ThumbnailStudio.

#include "material/material_json.h"
#include "preview/thumbnail_rig.h"
#include "render/scene_renderer.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lookbench {

struct ThumbnailImage {
    int size = 0;             // width = height, pixels
    std::vector<float> rgb;   // size * size * 3 display-encoded values in [0, 1], row 0 = TOP
    // 8-bit code values round(255 v), what writePng8() stores: the unit golden images compare in.
    std::vector<std::uint8_t> rgb8() const;
};

// Renders `document`'s material with `renderer` under `rig` into a size x size image. The renderer's
// environment must already be the rig's (ThumbnailStudio sets it). Fails (nullopt, *error naming the
// material file) for a size outside [8, 2048], a missing or unreadable texture, or a GL error.
std::optional<ThumbnailImage> renderThumbnail(SceneRenderer& renderer, const MaterialDocument& document, int size,
                                              std::string* error, const ThumbnailRig& rig = ThumbnailRig{});

// The rig's HDRI loaded and baked once, with the renderer that lights with it.
class ThumbnailStudio {
public:
    // Loads and bakes rig.hdri. nullptr and *error ("<hdri>: <reason>") if it cannot be read.
    static std::unique_ptr<ThumbnailStudio> create(std::string* error, const ThumbnailRig& rig = ThumbnailRig{});
    ~ThumbnailStudio();

    // renderThumbnail() with the rig's renderer; a shader compile failure becomes *error too.
    std::optional<ThumbnailImage> render(const MaterialDocument& document, int size, std::string* error);
    // Loads `jsonPath` and renders it; a missing texture is an error here (a thumbnail without its
    // maps would misrepresent the preset).
    std::optional<ThumbnailImage> renderFile(const std::string& jsonPath, int size, std::string* error);

    SceneRenderer& renderer() { return *m_renderer; }
    const ThumbnailRig& rig() const { return m_rig; }
    const std::string& hdriPath() const { return m_hdriPath; }

private:
    ThumbnailStudio(ShaderLibrary* shaders, const ThumbnailRig& rig) : m_shaders(shaders), m_rig(rig) {}
    std::unique_ptr<ShaderLibrary> m_shaders;
    ThumbnailRig m_rig;
    std::string m_hdriPath;
    // Declared after the shader library it uses, so it is destroyed first.
    std::unique_ptr<SceneRenderer> m_renderer;
};

} // namespace lookbench
