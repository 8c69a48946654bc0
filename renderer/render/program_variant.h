#pragma once
// Every program the scene renderer draws with, named by one 64-bit key (Filament's Variant.h): the
// pass and each #define it is built with. Equal keys are one program; packed() drops what a pass
// cannot use, so a scene setting that does not reach a pass never builds a second copy of it.
//
//   bits  0-31  material features (ShaderFeature, render/shader_key.h), normalised    PBR;
//               sky passes keep USE_IBL (bit 7) only
//   bits 32-33  EXTRA_POINT_LIGHTS = 0..3 (only with USE_PUNCTUAL_LIGHT)              PBR
//   bit  34     REFERENCE_IBL: the reference mode's Monte Carlo environment term      PBR
//   bit  35     SAMPLED_SPECULAR_IBL: the specular lobe by filtered importance        PBR with
//               sampling (RenderOptions::sampledSpecular)                              USE_IBL, not
//                                                                                      iridescent
//   bits 36-39  output: 0 scene-linear HDR, 1 + Tonemapper for DIRECT_DISPLAY with
//               its TONEMAP_* (the display folded into the pass)                       every pass
//   bits 40-42  ProgramPass
//   bits 43-44  BackgroundMode: SKY_ENVIRONMENT / SKY_BLURRED / SKY_COLOUR             sky passes
//   bits 45-48  RESOLVE_SAMPLES = 0..8 (the sky resolve's sample count)                sky resolve

#include "core/display_settings.h"
#include "gl/shader_library.h"
#include "render/shader_key.h"
#include "scene/scene_description.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace lookbench::render {

enum class ProgramPass : std::uint8_t {
    Pbr,         // pbr/pbr.*.glsl: the materials
    Skybox,      // scene/skybox.*.glsl: the 1-sample frame's sky, from the cube
    SkyboxFaces, // the same from the environment's face array (render/sky_faces.h)
    SkyResolve,  // scene/sky_resolve.*.glsl: MSAA resolve compositing the sky behind coverage
    SkyOnly,     // the resolve's sky alone, outside the coverage rectangle
    Gizmo,       // scene/gizmo.*.glsl: the light's marker
};
constexpr int kProgramPassCount = 6;

struct ProgramVariant {
    ProgramPass pass = ProgramPass::Pbr;
    ShaderKey features;
    int extraPointLights = 0;
    bool referenceIbl = false;
    bool sampledSpecular = false; // dropped under REFERENCE_IBL, without USE_IBL, with MATERIAL_IRIDESCENCE
    std::optional<Tonemapper> directDisplay; // set: the pass writes display-encoded colour
    BackgroundMode background = BackgroundMode::Environment;
    int resolveSamples = 0;

    // The key: the layout above, with every field the pass does not read set to zero.
    std::uint64_t packed() const;
    ShaderDefines defines() const;
    std::vector<ShaderStage> stages() const;
};

namespace variant_bits {
constexpr int kFeatures = 0, kFeatureWidth = 32;
constexpr int kExtraLights = 32, kExtraLightWidth = 2;
constexpr int kReferenceIbl = 34;
constexpr int kSampledSpecular = 35;
constexpr int kOutput = 36, kOutputWidth = 4;
constexpr int kPass = 40, kPassWidth = 3;
constexpr int kBackground = 43, kBackgroundWidth = 2;
constexpr int kResolveSamples = 45, kResolveSampleWidth = 4;
} // namespace variant_bits

static_assert(kShaderFeatureBits <= variant_bits::kFeatureWidth);
static_assert(kMaxExtraPointLights < (1 << variant_bits::kExtraLightWidth));
static_assert(variant_bits::kExtraLights + variant_bits::kExtraLightWidth <= variant_bits::kReferenceIbl);
static_assert(variant_bits::kSampledSpecular < variant_bits::kOutput);
static_assert(1 + int(Tonemapper::Hable) < (1 << variant_bits::kOutputWidth));
static_assert(kProgramPassCount <= (1 << variant_bits::kPassWidth));
static_assert(int(BackgroundMode::SolidColor) < (1 << variant_bits::kBackgroundWidth));
static_assert(8 < (1 << variant_bits::kResolveSampleWidth)); // render --samples tops out at 8
static_assert(variant_bits::kResolveSamples + variant_bits::kResolveSampleWidth <= 64);

} // namespace lookbench::render
