#pragma once
// An OpenColorIO config and what Lookbench asks of it: the lists for the Display panel, CPU conversion
// of texture colour spaces to the working space, and the display/view processors the display pass runs
// (on the GPU through OcioGpuTransform; on the CPU here, as its reference).
//
// The working space is the config's scene_linear role (linear Rec.709 in the shipped config,
// resources/ocio/config.ocio).

#include <OpenColorIO/OpenColorIO.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace lookbench {

namespace OCIO = OCIO_NAMESPACE;

// What a texture holds (CONVENTIONS.md, "Colour"): colour (base colour / albedo, emissive) is converted
// from its colour space; non-colour data (normal, ORM, height) never is, whatever space it names.
enum class TextureUsage { Colour, NonColour };

class OcioConfig {
public:
    // Each returns nullptr and sets *error to "<source>: <OCIO's message>" when the config fails to
    // load or validate.
    static std::shared_ptr<const OcioConfig> loadFile(const std::string& path, std::string* error);
    // From $OCIO; an error if it is unset or empty.
    static std::shared_ptr<const OcioConfig> fromEnvironment(std::string* error);
    // The config shipped in resources/ocio/config.ocio (found through dataFile()).
    static std::shared_ptr<const OcioConfig> builtin(std::string* error);
    // $OCIO when set, else the shipped config: what the editor and the CLI start with.
    static std::shared_ptr<const OcioConfig> startup(std::string* error);

    const std::string& source() const { return m_source; } // file it came from
    const OCIO::ConstConfigRcPtr& config() const { return m_config; }

    std::vector<std::string> displays() const;
    std::vector<std::string> views(const std::string& display) const;
    std::vector<std::string> looks() const;
    std::vector<std::string> colourSpaces() const;
    std::string defaultDisplay() const;
    std::string defaultView(const std::string& display) const;
    // The scene_linear role's colour space (the working space); the default role if that is missing.
    std::string workingSpace() const;
    // Whether the colour space is data (raw / non-colour), which is never converted.
    bool isData(const std::string& colourSpace) const;

    // Converts `pixelCount` packed RGB floats in place from `colourSpace` to the working space. Data
    // spaces and the working space itself leave the pixels untouched. Returns "" or the error (unknown
    // colour space, OCIO's message).
    std::string convertToWorkingSpace(const std::string& colourSpace, float* rgb, size_t pixelCount) const;

    // For the texture loader: converts a texture's packed RGB in place to the working space by its usage.
    // An empty colourSpace means defaultTextureColourSpace(). Returns "" or the error.
    std::string convertTexture(TextureUsage usage, const std::string& colourSpace, float* rgb,
                               size_t pixelCount) const;
    // The colour space assumed for colour textures that name none: the texture_paint role, else
    // "sRGB - Texture", else the working space.
    std::string defaultTextureColourSpace() const;

    // The display pipeline for one display/view (look: "" for the view's own looks, else replaces them):
    // working space -> exposure (dynamic, EV) -> display/view [look] -> display gamma (dynamic).
    // Returns nullptr and sets *error naming the display, view or look that is missing.
    OCIO::ConstProcessorRcPtr displayProcessor(const std::string& display, const std::string& view,
                                               const std::string& look, std::string* error) const;

    // The CPU reference of the GPU display transform: runs displayProcessor() on packed RGB in place
    // with the given exposure (EV) and display gamma (1 = none).
    std::string applyDisplayCpu(const std::string& display, const std::string& view, const std::string& look,
                                float exposureEV, float gamma, float* rgb, size_t pixelCount) const;

    // Sets the dynamic exposure (EV) and display gamma (1 = none) of a display processor's CPU or GPU
    // part. OCIO's ExposureContrastTransform takes the inverse of the display gamma, as ociodisplay does.
    static void setDynamicProperties(const OCIO::ConstCPUProcessorRcPtr& cpu, float exposureEV, float gamma);
    static void setDynamicProperties(const OCIO::GpuShaderDescRcPtr& gpu, float exposureEV, float gamma);

private:
    OcioConfig() = default;
    static std::shared_ptr<const OcioConfig> wrap(OCIO::ConstConfigRcPtr config, const std::string& source,
                                                  std::string* error);
    OCIO::ConstConfigRcPtr m_config;
    std::string m_source;
};

// The config in use, for the editor's Display panel: a failed load keeps the previous config and
// reports OCIO's message.
class OcioConfigSlot {
public:
    // Starts with OcioConfig::startup(); if even that fails, current() is nullptr and error() says why.
    OcioConfigSlot();
    // Loads `path`; on success it replaces the current config and returns "", else returns the error
    // and the current config stays.
    std::string load(const std::string& path);
    std::shared_ptr<const OcioConfig> current() const;
    const std::string& startupError() const { return m_startupError; }

private:
    mutable std::mutex m_mutex;
    std::shared_ptr<const OcioConfig> m_current;
    std::string m_startupError;
};

} // namespace lookbench
