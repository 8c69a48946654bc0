#include "render/program_variant.h"

#include "display/display_pass.h"

#include <string>

namespace lookbench::render {
namespace {

bool isSkyPass(ProgramPass p)
{
    return p == ProgramPass::Skybox || p == ProgramPass::SkyboxFaces || p == ProgramPass::SkyResolve ||
           p == ProgramPass::SkyOnly;
}

// The variant with every field its pass does not read reset, and the PBR features normalised.
ProgramVariant canonical(const ProgramVariant& v)
{
    ProgramVariant c;
    c.pass = v.pass;
    c.directDisplay = v.directDisplay;
    if (v.pass == ProgramPass::Pbr) {
        c.features = v.features.normalised();
        c.extraPointLights = c.features.has(ShaderFeature::UsePunctualLight) ? v.extraPointLights : 0;
        c.referenceIbl = v.referenceIbl;
        // The iridescent lobe keeps the split sum (pbr.frag.glsl): the bit would only build a copy.
        c.sampledSpecular = v.sampledSpecular && !v.referenceIbl && c.features.has(ShaderFeature::UseIbl) &&
                            !c.features.has(ShaderFeature::MaterialIridescence);
    } else if (isSkyPass(v.pass)) {
        c.features.set(ShaderFeature::UseIbl, v.features.has(ShaderFeature::UseIbl));
        c.background = v.background;
        c.resolveSamples = v.pass == ProgramPass::SkyResolve ? v.resolveSamples : 0;
    }
    return c;
}

const char* backgroundDefine(BackgroundMode m)
{
    switch (m) {
    case BackgroundMode::Environment: return "SKY_ENVIRONMENT";
    case BackgroundMode::BlurredEnvironment: return "SKY_BLURRED";
    case BackgroundMode::SolidColor: return "SKY_COLOUR";
    }
    return "SKY_ENVIRONMENT";
}

} // namespace

std::uint64_t ProgramVariant::packed() const
{
    using namespace variant_bits;
    const ProgramVariant c = canonical(*this);
    const std::uint64_t output = c.directDisplay ? 1u + unsigned(*c.directDisplay) : 0u;
    return (std::uint64_t(c.features.bits()) << kFeatures) | (std::uint64_t(c.extraPointLights) << kExtraLights) |
           (std::uint64_t(c.referenceIbl) << kReferenceIbl) | (std::uint64_t(c.sampledSpecular) << kSampledSpecular) |
           (output << kOutput) | (std::uint64_t(c.pass) << kPass) | (std::uint64_t(c.background) << kBackground) |
           (std::uint64_t(c.resolveSamples) << kResolveSamples);
}

ShaderDefines ProgramVariant::defines() const
{
    const ProgramVariant c = canonical(*this);
    ShaderDefines d;
    if (c.pass == ProgramPass::Pbr) {
        d = c.features.defines();
        if (c.referenceIbl)
            d.emplace("REFERENCE_IBL", "1");
        if (c.sampledSpecular)
            d.emplace("SAMPLED_SPECULAR_IBL", "1");
        if (c.extraPointLights > 0)
            d.emplace("EXTRA_POINT_LIGHTS", std::to_string(c.extraPointLights));
    } else if (isSkyPass(c.pass)) {
        const bool useIbl = c.features.has(ShaderFeature::UseIbl);
        d.emplace(backgroundDefine(c.background), "1");
        if (useIbl)
            d.emplace("USE_IBL", "1");
        if (useIbl && c.pass == ProgramPass::SkyboxFaces && c.background == BackgroundMode::Environment)
            d.emplace("SKY_FACES", "1");
        if (c.pass == ProgramPass::SkyResolve || c.pass == ProgramPass::SkyOnly)
            d.emplace("RESOLVE_SAMPLES", std::to_string(c.resolveSamples));
    }
    if (c.directDisplay) {
        d.emplace("DIRECT_DISPLAY", "1");
        d.emplace(tonemapperDefine(*c.directDisplay), "1");
    }
    return d;
}

std::vector<ShaderStage> ProgramVariant::stages() const
{
    switch (pass) {
    case ProgramPass::Pbr:
        return {{GL_VERTEX_SHADER, "pbr/pbr.vert.glsl"}, {GL_FRAGMENT_SHADER, "pbr/pbr.frag.glsl"}};
    case ProgramPass::Skybox:
    case ProgramPass::SkyboxFaces:
        return {{GL_VERTEX_SHADER, "scene/skybox.vert.glsl"}, {GL_FRAGMENT_SHADER, "scene/skybox.frag.glsl"}};
    case ProgramPass::SkyResolve:
    case ProgramPass::SkyOnly:
        return {{GL_VERTEX_SHADER, "scene/sky_resolve.vert.glsl"}, {GL_FRAGMENT_SHADER, "scene/sky_resolve.frag.glsl"}};
    case ProgramPass::Gizmo:
        return {{GL_VERTEX_SHADER, "scene/gizmo.vert.glsl"}, {GL_FRAGMENT_SHADER, "scene/gizmo.frag.glsl"}};
    }
    return {};
}

} // namespace lookbench::render
