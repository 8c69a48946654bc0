#pragma once
// Material textures on the GPU, loaded once per (path, colour space) through OpenImageIO, with a full
// mip chain and trilinear + anisotropic filtering. Colour slots (sRGB) of 8-bit files use
// GL_SRGB8_ALPHA8 so the sampler decodes before filtering; 16-bit and float files are decoded on the
// CPU into RGBA16F. Data slots (Raw / Linear) are never converted. Ocio slots are converted on the
// CPU from the named colour space to the config's working space (OcioConfig::convertToWorkingSpace).

#include "display/ocio_config.h"
#include "gl/gl_objects.h"
#include "material/material.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lookbench {
struct OrmInputs; // material/orm_packing.h
}

namespace lookbench::render {

struct CachedTexture {
    gl::Texture texture;
    int width = 0;
    int height = 0;
    int channels = 0;
};

class TextureCache {
public:
    // The texture for `ref`, loading it on first use; 0 when it cannot be loaded (the reason, naming
    // the file, is queued for takeErrors() once, and the failure is cached so it is not retried per frame).
    GLuint get(const TextureRef& ref);
    std::vector<std::string> takeErrors();
    // The ORM texture for `inputs`: the ORM map as get() loads it when no separate map is named,
    // otherwise the packed RGB (material/orm_packing.h; RGBA8 when every input is 8-bit codes, else
    // RGBA16) cached by every input's (path, channel).
    GLuint getOrm(const OrmInputs& inputs);
    // A 1x1 white RGBA8 texture (what an empty lobe factor slot reads), made on first use.
    GLuint white();
    // What loading changed but did not refuse (a texture reduced to the GPU's size limit, NaN or Inf
    // set to 0), naming the file; queued once per texture.
    std::vector<std::string> takeNotes();
    // Forgets everything (e.g. after the files changed on disk).
    void clear();
    std::size_t size() const { return m_textures.size(); }
    // The config Ocio slots convert with; without one the first Ocio texture loads OcioConfig::startup().
    void setOcioConfig(std::shared_ptr<const OcioConfig> config);

private:
    std::shared_ptr<const OcioConfig> m_ocio;
    std::map<std::string, CachedTexture> m_textures; // key: colour space + '|' + path
    std::vector<std::string> m_errors;
    std::vector<std::string> m_notes;
    gl::Texture m_white;
};

} // namespace lookbench::render
