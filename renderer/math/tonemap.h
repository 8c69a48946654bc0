#pragma once
// CPU reference of the display pass (CONVENTIONS.md, "Display"): scene-linear -> exposure (2^EV) ->
// input guard -> tonemapper -> display encoding. shaders/display/*.glsl compute the same in the same
// order, so tests compare the GPU against these functions texel by texel. All in float, as the GPU does.
// The GLSL twins (display/tonemap.glsl, display/encoding.glsl) have the same names; apply() is tonemap().
//
// Tonemappers take linear Rec.709 in [0, kMaxTonemapInput] (see guardInput) and return linear Rec.709
// in [0, 1].

#include "core/display_settings.h"

#include <glm/glm.hpp>

namespace lookbench::tonemap {

// Largest value handed to a tonemapper: the half-float maximum. Every curve here is saturated (within
// 1e-5 of its limit) long before it, and it keeps x * x inside float range, so +Inf and 1e30 give the
// same finite white as any very bright pixel instead of Inf / Inf = NaN.
constexpr float kMaxTonemapInput = 65504.0f;

// NaN -> 0, negative (and -Inf) -> 0, above kMaxTonemapInput (and +Inf) -> kMaxTonemapInput, per channel.
glm::vec3 guardInput(glm::vec3 exposed);

// 2^EV, the exposure multiplier.
float exposureScale(float exposureEV);

glm::vec3 linearClamp(glm::vec3 x);
// x / (1 + x) per channel (Reinhard et al. 2002, eq. 3).
glm::vec3 reinhard(glm::vec3 x);
// x (1 + x / w^2) / (1 + x) per channel (Reinhard et al. 2002, eq. 4): w maps to 1. w is kept >= 1e-3.
glm::vec3 reinhardExtended(glm::vec3 x, float whitePoint);
// Narkowicz 2015 "ACES Filmic Tone Mapping Curve", per channel, no pre-scale:
// clamp(x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), 0, 1).
glm::vec3 acesNarkowicz(glm::vec3 x);
// The same curve after its customary 0.6 pre-exposure (the blog post's "exposure bias").
glm::vec3 acesNarkowiczPreExposed(glm::vec3 x);
// Stephen Hill's "ACESFitted" (BakingLab): sRGB -> AP1-ish input matrix (with the RRT's saturation),
// RRTAndODTFit rational curve, ODT matrix back to sRGB, clamp.
glm::vec3 acesHill(glm::vec3 x);
// Khronos PBR Neutral, exactly the reference (KhronosGroup/ToneMapping, PBR_Neutral):
// startCompression = 0.8 - 0.04, desaturation = 0.15.
glm::vec3 pbrNeutral(glm::vec3 x);
// Blender 4's AgX Base (Eary Chow's AgX, the AgX_Base_sRGB LUT's generator AgXBasesRGB.py) in its
// closed form: linear Rec.709 -> Rec.2020 + AgX inset, log2 around 0.18 over [-10, +6.5] stops, the
// two-part power sigmoid (pivot at 0.18 -> 0.18^(1/2.4), exponent 1.5), 2.4 power back to linear,
// outset + Rec.2020 -> Rec.709. Without the generator's guard rails and chroma-angle mix, which need LUTs.
glm::vec3 agx(glm::vec3 x);
// Hable 2010 "Uncharted 2" filmic curve f with A..F = 0.15, 0.50, 0.10, 0.20, 0.02, 0.30, normalised by
// f(11.2) so 11.2 maps to 1; no exposure bias (use the exposure instead).
glm::vec3 hable(glm::vec3 x);
constexpr float kHableWhitePoint = 11.2f;

// The tonemapper `t` on an already guarded input.
glm::vec3 apply(Tonemapper t, glm::vec3 guarded, float whitePoint);

// Display encodings of linear [0, 1] (clamped first).
float encodeSrgb(float linear); // IEC 61966-2-1 piecewise
// Pure power 1 / gamma, gamma clamped to [kMinGamma, kMaxGamma].
float encodeGamma(float linear, float gamma);
constexpr float kMinGamma = 1.0f;
constexpr float kMaxGamma = 2.2f;

// Rec.709 luminance weights.
float luminance(glm::vec3 linear);
// The false-colour band of an exposed scene-linear pixel: round(log2(Y / 0.18)) clamped to
// [-kFalseColourStops, kFalseColourStops]; Y <= 0 or NaN gives the lowest band.
int falseColourStop(glm::vec3 exposed);
constexpr int kFalseColourStops = 5;
// The band's display colour (already display-encoded): purple, blue ... grey at 0 stops ... red, white.
glm::vec3 falseColourPalette(int stop);
// Clipping indicator colours (display values): any channel encodes to 255, or all to 0.
constexpr glm::vec3 kClippedHighColour{1.0f, 0.0f, 1.0f};
constexpr glm::vec3 kClippedLowColour{0.0f, 0.0f, 1.0f};

// The whole non-OCIO display pass for one pixel, as DisplayPass computes it: with settings.encode the
// display-encoded value, else the tonemapped linear value (views give display colours either way).
// settings.encoding == Ocio is outside this reference (OCIO's CPU processor is that one's reference);
// it is treated here as no encoding.
glm::vec3 displayPixel(glm::vec3 sceneLinear, const DisplaySettings& settings);

} // namespace lookbench::tonemap
