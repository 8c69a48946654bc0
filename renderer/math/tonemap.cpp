#include "math/tonemap.h"

#include <algorithm>
#include <cmath>

namespace lookbench::tonemap {
namespace {
glm::vec3 clamp01(glm::vec3 v) { return glm::clamp(v, glm::vec3(0.0f), glm::vec3(1.0f)); }

float narkowicz(float x) { return std::clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f); }

float rrtAndOdtFit(float v)
{
    const float a = v * (v + 0.0245786f) - 0.000090537f;
    const float b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
    return a / b;
}

float hableCurve(float x)
{
    constexpr float A = 0.15f, B = 0.50f, C = 0.10f, D = 0.20f, E = 0.02f, F = 0.30f;
    return (x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F) - E / F;
}

// Eary Chow's sigmoid on the normalised log value t >= 0 (pivot p = 10 / 16.5, where 0.18 lands).
// Written with ((t - p) / (1 - p))^1.5 above the pivot instead of the generator's
// ((p - 1) / (p - t))^-1.5, which divides by zero at t = p.
float agxSigmoid(float t)
{
    constexpr float kLogMin = -10.0f, kLogMax = 6.5f;
    constexpr float p = -kLogMin / (kLogMax - kLogMin);
    constexpr float kPower = 1.5f;
    float a;
    if (t < p)
        a = (10.858542784410849080f - 1.0f / std::pow(p, kPower)) * std::pow(p - t, kPower);
    else
        a = (-1.0f + 10.191614048660063014f * std::pow(1.0f - p, kPower)) * std::pow((t - p) / (1.0f - p), kPower);
    // At t = 0 the two constants cancel to within float rounding; keep the base >= 0 for pow.
    const float encoded = std::max(0.48943708957387834110f + 2.4f * (t - p) / std::pow(1.0f + a, 1.0f / kPower), 0.0f);
    return std::pow(encoded, 2.4f);
}
} // namespace

glm::vec3 guardInput(glm::vec3 v)
{
    for (int i = 0; i < 3; ++i)
        v[i] = std::isnan(v[i]) ? 0.0f : std::clamp(v[i], 0.0f, kMaxTonemapInput);
    return v;
}

float exposureScale(float exposureEV) { return std::exp2(exposureEV); }

glm::vec3 linearClamp(glm::vec3 x) { return clamp01(x); }

glm::vec3 reinhard(glm::vec3 x) { return clamp01(x / (1.0f + x)); }

glm::vec3 reinhardExtended(glm::vec3 x, float whitePoint)
{
    const float w = std::max(whitePoint, 1e-3f);
    return clamp01(x * (1.0f + x / (w * w)) / (1.0f + x));
}

glm::vec3 acesNarkowicz(glm::vec3 x) { return {narkowicz(x.r), narkowicz(x.g), narkowicz(x.b)}; }

glm::vec3 acesNarkowiczPreExposed(glm::vec3 x) { return acesNarkowicz(0.6f * x); }

glm::vec3 acesHill(glm::vec3 x)
{
    // Column-major, as GLSL's mat3(...): the transposes of BakingLab's row-major HLSL tables.
    const glm::mat3 input(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f, 0.01566f, 0.83777f);
    const glm::mat3 output(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f, -0.07367f, -0.00605f,
                           1.07602f);
    glm::vec3 v = input * x;
    v = {rrtAndOdtFit(v.r), rrtAndOdtFit(v.g), rrtAndOdtFit(v.b)};
    return clamp01(output * v);
}

glm::vec3 pbrNeutral(glm::vec3 color)
{
    constexpr float startCompression = 0.8f - 0.04f;
    constexpr float desaturation = 0.15f;
    const float x = std::min(color.r, std::min(color.g, color.b));
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    color -= offset;
    const float peak = std::max(color.r, std::max(color.g, color.b));
    if (peak < startCompression)
        return clamp01(color);
    constexpr float d = 1.0f - startCompression;
    const float newPeak = 1.0f - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    const float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
    return clamp01(glm::mix(color, glm::vec3(newPeak), g));
}

glm::vec3 agx(glm::vec3 x)
{
    // Linear Rec.709 -> Rec.2020 combined with AgX's inset, and AgX's outset combined with
    // Rec.2020 -> Rec.709 (column-major), as derived for the closed form of Blender's AgX Base.
    const glm::mat3 inset(0.54490813676363087053f, 0.14044005884001287035f, 0.088827411851915368603f,
                          0.37377945959812267119f, 0.75410959864013760045f, 0.17887712465043811023f,
                          0.081384976686407536266f, 0.10543358536857773485f, 0.73224999956948382528f);
    const glm::mat3 outset(1.9645509602733325934f, -0.29932243390911083839f, -0.16436833806080403409f,
                           -0.85585845117807513559f, 1.3264510741502356555f, -0.23822464068860595117f,
                           -0.10886710826831608324f, -0.027084020983874825605f, 1.402665347143271889f);
    constexpr float kLogMin = -10.0f, kLogMax = 6.5f, kMidGrey = 0.18f;
    // 2e-10 keeps log2 finite after the inset (every row sums to ~1, so the result is >= 1e-10).
    glm::vec3 v = inset * glm::max(x, glm::vec3(2e-10f));
    for (int i = 0; i < 3; ++i) {
        const float t = std::max((std::log2(v[i] / kMidGrey) - kLogMin) / (kLogMax - kLogMin), 0.0f);
        v[i] = agxSigmoid(t);
    }
    return clamp01(outset * v);
}

glm::vec3 hable(glm::vec3 x)
{
    const float white = hableCurve(kHableWhitePoint);
    return clamp01(glm::vec3(hableCurve(x.r), hableCurve(x.g), hableCurve(x.b)) / white);
}

glm::vec3 apply(Tonemapper t, glm::vec3 x, float whitePoint)
{
    switch (t) {
    case Tonemapper::Linear: return linearClamp(x);
    case Tonemapper::Reinhard: return reinhard(x);
    case Tonemapper::ReinhardExtended: return reinhardExtended(x, whitePoint);
    case Tonemapper::AcesNarkowicz: return acesNarkowicz(x);
    case Tonemapper::AcesNarkowiczPreExposed: return acesNarkowiczPreExposed(x);
    case Tonemapper::AcesHill: return acesHill(x);
    case Tonemapper::PbrNeutral: return pbrNeutral(x);
    case Tonemapper::AgX: return agx(x);
    case Tonemapper::Hable: return hable(x);
    }
    return linearClamp(x);
}

float encodeSrgb(float linear)
{
    const float x = std::clamp(linear, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float encodeGamma(float linear, float gamma)
{
    const float g = std::clamp(gamma, kMinGamma, kMaxGamma);
    return std::pow(std::clamp(linear, 0.0f, 1.0f), 1.0f / g);
}

float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

int falseColourStop(glm::vec3 exposed)
{
    const float y = luminance(exposed);
    if (!(y > 0.0f))
        return -kFalseColourStops;
    const float stops = std::floor(std::log2(y / 0.18f) + 0.5f);
    return int(std::clamp(stops, float(-kFalseColourStops), float(kFalseColourStops)));
}

glm::vec3 falseColourPalette(int stop)
{
    static const glm::vec3 palette[2 * kFalseColourStops + 1] = {
        {0.30f, 0.00f, 0.50f}, // -5 and below: purple
        {0.00f, 0.00f, 1.00f}, // -4: blue
        {0.00f, 0.45f, 1.00f}, // -3: sky blue
        {0.00f, 0.75f, 0.75f}, // -2: cyan
        {0.00f, 0.55f, 0.20f}, // -1: green
        {0.50f, 0.50f, 0.50f}, //  0: middle grey
        {0.60f, 0.90f, 0.20f}, // +1: lime
        {1.00f, 1.00f, 0.00f}, // +2: yellow
        {1.00f, 0.60f, 0.00f}, // +3: orange
        {1.00f, 0.00f, 0.00f}, // +4: red
        {1.00f, 1.00f, 1.00f}, // +5 and above: white
    };
    return palette[std::clamp(stop, -kFalseColourStops, kFalseColourStops) + kFalseColourStops];
}

glm::vec3 displayPixel(glm::vec3 sceneLinear, const DisplaySettings& s)
{
    const glm::vec3 exposed = sceneLinear * exposureScale(s.exposureEV);
    if (s.view == DisplayView::FalseColour)
        return falseColourPalette(falseColourStop(guardInput(exposed)));
    const glm::vec3 mapped = apply(s.tonemapper, guardInput(exposed), s.whitePoint);
    glm::vec3 encoded = mapped;
    if (s.encoding == DisplayEncoding::Srgb)
        encoded = {encodeSrgb(mapped.r), encodeSrgb(mapped.g), encodeSrgb(mapped.b)};
    else if (s.encoding == DisplayEncoding::Gamma)
        encoded = {encodeGamma(mapped.r, s.gamma), encodeGamma(mapped.g, s.gamma), encodeGamma(mapped.b, s.gamma)};
    if (s.view == DisplayView::Clipping) {
        // 8-bit code values 255 and 0: the encoded value rounds there.
        constexpr float kHigh = 254.5f / 255.0f, kLow = 0.5f / 255.0f;
        if (encoded.r >= kHigh || encoded.g >= kHigh || encoded.b >= kHigh)
            return kClippedHighColour;
        if (encoded.r < kLow && encoded.g < kLow && encoded.b < kLow)
            return kClippedLowColour;
    }
    return s.encode ? encoded : mapped;
}

} // namespace lookbench::tonemap
