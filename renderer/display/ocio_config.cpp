#include "display/ocio_config.h"

#include "core/data_paths.h"
#include "core/input_file.h"

#include <algorithm>
#include <cstdlib>
#include <exception>

namespace lookbench {
namespace {
std::string join(const std::vector<std::string>& names)
{
    std::string out;
    for (const auto& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out;
}

// The LUT files a transform reads (FileTransform sources, through groups), as the config resolves them.
void collectFiles(const OCIO::ConstConfigRcPtr& config, const OCIO::ConstTransformRcPtr& transform,
                  std::vector<std::pair<std::string, std::string>>& out)
{
    if (!transform)
        return;
    if (auto file = OCIO::DynamicPtrCast<const OCIO::FileTransform>(transform)) {
        try {
            out.emplace_back(file->getSrc(), config->getCurrentContext()->resolveFileLocation(file->getSrc()));
        } catch (const std::exception&) {
            // Not found: OCIO names it when the transform is used.
        }
    } else if (auto group = OCIO::DynamicPtrCast<const OCIO::GroupTransform>(transform)) {
        for (int i = 0; i < group->getNumTransforms(); ++i)
            collectFiles(config, group->getTransform(i), out);
    }
}

// OCIO opens LUT files itself: a FIFO or /dev/zero named in a config would block or fill memory. Every
// file the config's colour spaces, looks and view transforms read goes through the input-file gate.
std::string checkLutFiles(const OCIO::ConstConfigRcPtr& config)
{
    std::vector<std::pair<std::string, std::string>> files;
    for (int i = 0; i < config->getNumColorSpaces(); ++i)
        if (auto cs = config->getColorSpace(config->getColorSpaceNameByIndex(i))) {
            collectFiles(config, cs->getTransform(OCIO::COLORSPACE_DIR_TO_REFERENCE), files);
            collectFiles(config, cs->getTransform(OCIO::COLORSPACE_DIR_FROM_REFERENCE), files);
        }
    for (int i = 0; i < config->getNumLooks(); ++i)
        if (auto look = config->getLook(config->getLookNameByIndex(i))) {
            collectFiles(config, look->getTransform(), files);
            collectFiles(config, look->getInverseTransform(), files);
        }
    for (int i = 0; i < config->getNumViewTransforms(); ++i)
        if (auto vt = config->getViewTransform(config->getViewTransformNameByIndex(i))) {
            collectFiles(config, vt->getTransform(OCIO::VIEWTRANSFORM_DIR_TO_REFERENCE), files);
            collectFiles(config, vt->getTransform(OCIO::VIEWTRANSFORM_DIR_FROM_REFERENCE), files);
        }
    for (const auto& [src, resolved] : files)
        if (std::string why = checkInputFile(resolved, InputKind::ColourLut); !why.empty())
            return "LUT '" + src + "' (" + resolved + "): " + why;
    return {};
}

template <typename Owner>
void setDouble(const Owner& owner, OCIO::DynamicPropertyType type, double value)
{
    // A property the optimiser dropped (e.g. a view with no gamma stage) is simply absent: not an error.
    try {
        OCIO::DynamicPropertyRcPtr property = owner->getDynamicProperty(type);
        OCIO::DynamicPropertyValue::AsDouble(property)->setValue(value);
    } catch (const std::exception&) {
    }
}
} // namespace

std::shared_ptr<const OcioConfig> OcioConfig::wrap(OCIO::ConstConfigRcPtr config, const std::string& source,
                                                   std::string* error)
{
    try {
        config->validate();
        if (std::string why = checkLutFiles(config); !why.empty()) {
            if (error)
                *error = source + ": " + why;
            return nullptr;
        }
    } catch (const std::exception& e) {
        if (error)
            *error = source + ": " + e.what();
        return nullptr;
    }
    auto result = std::shared_ptr<OcioConfig>(new OcioConfig);
    result->m_config = std::move(config);
    result->m_source = source;
    return result;
}

std::shared_ptr<const OcioConfig> OcioConfig::loadFile(const std::string& path, std::string* error)
{
    if (std::string why = checkInputFile(path, InputKind::OcioConfig); !why.empty()) {
        if (error)
            *error = path + ": " + why;
        return nullptr;
    }
    try {
        return wrap(OCIO::Config::CreateFromFile(path.c_str()), path, error);
    } catch (const std::exception& e) { // OCIO::Exception, and whatever its YAML reader lets through
        if (error)
            *error = path + ": " + e.what();
        return nullptr;
    }
}

std::shared_ptr<const OcioConfig> OcioConfig::fromEnvironment(std::string* error)
{
    const char* env = std::getenv("OCIO");
    if (!env || !*env) {
        if (error)
            *error = "$OCIO: not set";
        return nullptr;
    }
    return loadFile(env, error);
}

std::shared_ptr<const OcioConfig> OcioConfig::builtin(std::string* error)
{
    try {
        return loadFile(dataFile("ocio/config.ocio").string(), error);
    } catch (const std::exception& e) {
        if (error)
            *error = e.what();
        return nullptr;
    }
}

std::shared_ptr<const OcioConfig> OcioConfig::startup(std::string* error)
{
    const char* env = std::getenv("OCIO");
    if (env && *env)
        return fromEnvironment(error);
    return builtin(error);
}

std::vector<std::string> OcioConfig::displays() const
{
    std::vector<std::string> out;
    for (int i = 0; i < m_config->getNumDisplays(); ++i)
        out.emplace_back(m_config->getDisplay(i));
    return out;
}

std::vector<std::string> OcioConfig::views(const std::string& display) const
{
    std::vector<std::string> out;
    for (int i = 0; i < m_config->getNumViews(display.c_str()); ++i)
        out.emplace_back(m_config->getView(display.c_str(), i));
    return out;
}

std::vector<std::string> OcioConfig::looks() const
{
    std::vector<std::string> out;
    for (int i = 0; i < m_config->getNumLooks(); ++i)
        out.emplace_back(m_config->getLookNameByIndex(i));
    return out;
}

std::vector<std::string> OcioConfig::colourSpaces() const
{
    std::vector<std::string> out;
    for (int i = 0; i < m_config->getNumColorSpaces(); ++i)
        out.emplace_back(m_config->getColorSpaceNameByIndex(i));
    return out;
}

std::string OcioConfig::defaultDisplay() const { return m_config->getDefaultDisplay(); }

std::string OcioConfig::defaultView(const std::string& display) const
{
    return m_config->getDefaultView(display.c_str());
}

std::string OcioConfig::workingSpace() const
{
    if (auto cs = m_config->getColorSpace(OCIO::ROLE_SCENE_LINEAR))
        return cs->getName();
    if (auto cs = m_config->getColorSpace(OCIO::ROLE_DEFAULT))
        return cs->getName();
    return {};
}

bool OcioConfig::isData(const std::string& colourSpace) const
{
    auto cs = m_config->getColorSpace(colourSpace.c_str());
    return cs && cs->isData();
}

std::string OcioConfig::convertToWorkingSpace(const std::string& colourSpace, float* rgb, size_t pixelCount) const
{
    auto cs = m_config->getColorSpace(colourSpace.c_str());
    if (!cs)
        return m_source + ": no colour space '" + colourSpace + "' (it has: " + join(colourSpaces()) + ")";
    const std::string working = workingSpace();
    if (cs->isData() || working == cs->getName() || pixelCount == 0)
        return {};
    try {
        auto cpu = m_config->getProcessor(cs->getName(), working.c_str())->getDefaultCPUProcessor();
        OCIO::PackedImageDesc image(rgb, long(pixelCount), 1, 3);
        cpu->apply(image);
    } catch (const std::exception& e) {
        return m_source + ": converting '" + colourSpace + "' to '" + working + "': " + e.what();
    }
    return {};
}

std::string OcioConfig::defaultTextureColourSpace() const
{
    if (auto cs = m_config->getColorSpace(OCIO::ROLE_TEXTURE_PAINT))
        return cs->getName();
    if (auto cs = m_config->getColorSpace("sRGB - Texture"))
        return cs->getName();
    return workingSpace();
}

std::string OcioConfig::convertTexture(TextureUsage usage, const std::string& colourSpace, float* rgb,
                                       size_t pixelCount) const
{
    if (usage == TextureUsage::NonColour)
        return {};
    return convertToWorkingSpace(colourSpace.empty() ? defaultTextureColourSpace() : colourSpace, rgb, pixelCount);
}

OCIO::ConstProcessorRcPtr OcioConfig::displayProcessor(const std::string& display, const std::string& view,
                                                       const std::string& look, std::string* error) const
{
    auto fail = [&](const std::string& message) {
        if (error)
            *error = m_source + ": " + message;
        return OCIO::ConstProcessorRcPtr();
    };
    const auto allDisplays = displays();
    if (std::find(allDisplays.begin(), allDisplays.end(), display) == allDisplays.end())
        return fail("no display '" + display + "' (it has: " + join(allDisplays) + ")");
    const auto allViews = views(display);
    if (std::find(allViews.begin(), allViews.end(), view) == allViews.end())
        return fail("display '" + display + "' has no view '" + view + "' (it has: " + join(allViews) + ")");
    if (!look.empty() && !m_config->getLook(look.c_str()))
        return fail("no look '" + look + "' (it has: " + join(looks()) + ")");
    try {
        auto transform = OCIO::DisplayViewTransform::Create();
        transform->setSrc(workingSpace().c_str());
        transform->setDisplay(display.c_str());
        transform->setView(view.c_str());

        // Exposure on scene-linear values: 2^EV, independent of the pivot in the linear style.
        auto exposure = OCIO::ExposureContrastTransform::Create();
        exposure->setStyle(OCIO::EXPOSURE_CONTRAST_LINEAR);
        exposure->setPivot(0.18);
        exposure->makeExposureDynamic();
        // Gamma on display values around 1 (the video style), as ociodisplay's gamma slider.
        auto gamma = OCIO::ExposureContrastTransform::Create();
        gamma->setStyle(OCIO::EXPOSURE_CONTRAST_VIDEO);
        gamma->setPivot(1.0);
        gamma->makeGammaDynamic();

        auto pipeline = OCIO::LegacyViewingPipeline::Create();
        pipeline->setDisplayViewTransform(transform);
        pipeline->setLinearCC(exposure);
        pipeline->setDisplayCC(gamma);
        if (!look.empty()) {
            pipeline->setLooksOverrideEnabled(true);
            pipeline->setLooksOverride(look.c_str());
        }
        return pipeline->getProcessor(m_config);
    } catch (const std::exception& e) {
        return fail(display + " / " + view + ": " + e.what());
    }
}

std::string OcioConfig::applyDisplayCpu(const std::string& display, const std::string& view, const std::string& look,
                                        float exposureEV, float gamma, float* rgb, size_t pixelCount) const
{
    std::string error;
    auto processor = displayProcessor(display, view, look, &error);
    if (!processor)
        return error;
    try {
        auto cpu = processor->getDefaultCPUProcessor();
        setDynamicProperties(cpu, exposureEV, gamma);
        OCIO::PackedImageDesc image(rgb, long(pixelCount), 1, 3);
        cpu->apply(image);
    } catch (const std::exception& e) {
        return m_source + ": " + display + " / " + view + ": " + e.what();
    }
    return {};
}

void OcioConfig::setDynamicProperties(const OCIO::ConstCPUProcessorRcPtr& cpu, float exposureEV, float gamma)
{
    setDouble(cpu, OCIO::DYNAMIC_PROPERTY_EXPOSURE, double(exposureEV));
    setDouble(cpu, OCIO::DYNAMIC_PROPERTY_GAMMA, 1.0 / std::max(double(gamma), 1e-3));
}

void OcioConfig::setDynamicProperties(const OCIO::GpuShaderDescRcPtr& gpu, float exposureEV, float gamma)
{
    setDouble(gpu, OCIO::DYNAMIC_PROPERTY_EXPOSURE, double(exposureEV));
    setDouble(gpu, OCIO::DYNAMIC_PROPERTY_GAMMA, 1.0 / std::max(double(gamma), 1e-3));
}

OcioConfigSlot::OcioConfigSlot() { m_current = OcioConfig::startup(&m_startupError); }

std::string OcioConfigSlot::load(const std::string& path)
{
    std::string error;
    auto config = OcioConfig::loadFile(path, &error);
    if (!config)
        return error;
    std::lock_guard lock(m_mutex);
    m_current = std::move(config);
    return {};
}

std::shared_ptr<const OcioConfig> OcioConfigSlot::current() const
{
    std::lock_guard lock(m_mutex);
    return m_current;
}

} // namespace lookbench
