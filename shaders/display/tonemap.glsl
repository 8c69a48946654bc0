// Tonemappers: linear Rec.709 in [0, MAX_TONEMAP_INPUT] -> linear Rec.709 in [0, 1].
// GLSL twin of renderer/math/tonemap.cpp (the CPU reference the tests compare against), same function
// names; keep in step.
// Exactly one TONEMAP_* is defined per program; tonemap() dispatches at compile time.

// Half-float maximum: see kMaxTonemapInput.
const float MAX_TONEMAP_INPUT = 65504.0;

// NaN -> 0, negative -> 0, above MAX_TONEMAP_INPUT (and +Inf) -> MAX_TONEMAP_INPUT.
vec3 guardInput(vec3 v)
{
    v = mix(v, vec3(0.0), isnan(v));
    return clamp(v, vec3(0.0), vec3(MAX_TONEMAP_INPUT));
}

// x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), Narkowicz 2015.
vec3 acesNarkowicz(vec3 x)
{
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// Stephen Hill's ACESFitted (BakingLab), matrices column-major.
vec3 acesHill(vec3 x)
{
    const mat3 inputMatrix = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
    const mat3 outputMatrix = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
    vec3 v = inputMatrix * x;
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return clamp(outputMatrix * (a / b), 0.0, 1.0);
}

// Khronos PBR Neutral (KhronosGroup/ToneMapping). The reference computes newPeak = 1 - d^2 / u
// (u = peak + d - startCompression), then divides by peak and by q = 1 + desaturation (peak - newPeak):
// three divisions, each waiting for the one before. With w = u - d^2, exactly,
//     newPeak = w / u,  newPeak / peak = w / (peak u),  1 / q = u / (desaturation ((peak - 1) u + d^2) + u),
// two divisions that depend on peak alone: a shorter chain of dependent operations per pixel
// (measured: docs/performance.md). renderer/math/tonemap.cpp keeps the reference form; the two
// agree to a few float ulp.
vec3 pbrNeutral(vec3 color)
{
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    const float d = 1.0 - startCompression;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    float u = peak + d - startCompression;
    float w = u - d * d;
    float reciprocal = 1.0 / (peak * u);
    float newPeak = w * peak * reciprocal;
    float inverseQ = u / (desaturation * ((peak - 1.0) * u + d * d) + u);
    vec3 compressed = mix(color * (w * reciprocal), vec3(newPeak), 1.0 - inverseQ);
    // Below the shoulder the colour passes unchanged. The compressed value is unused there and may
    // be Inf or NaN (peak 0 for black); the selection drops it rather than mixing it in.
    return clamp(peak < startCompression ? color : compressed, 0.0, 1.0);
}

// Blender 4's AgX Base in closed form (Eary Chow's generator without guard rails); see tonemap.h.
vec3 agx(vec3 x)
{
    const mat3 inset = mat3(0.54490813676363087053, 0.14044005884001287035, 0.088827411851915368603,
                            0.37377945959812267119, 0.75410959864013760045, 0.17887712465043811023,
                            0.081384976686407536266, 0.10543358536857773485, 0.73224999956948382528);
    const mat3 outset = mat3(1.9645509602733325934, -0.29932243390911083839, -0.16436833806080403409,
                             -0.85585845117807513559, 1.3264510741502356555, -0.23822464068860595117,
                             -0.10886710826831608324, -0.027084020983874825605, 1.402665347143271889);
    const float logMin = -10.0;
    const float logMax = 6.5;
    const float pivot = -logMin / (logMax - logMin);
    const float power = 1.5;
    vec3 v = inset * max(x, vec3(2e-10));
    vec3 t = max((log2(v / 0.18) - logMin) / (logMax - logMin), 0.0);
    // Both branches are evaluated; the max() keep the unused one's pow bases >= 0 so no NaN appears.
    vec3 below = (10.858542784410849080 - 1.0 / pow(pivot, power)) * pow(max(pivot - t, 0.0), vec3(power));
    vec3 above = (-1.0 + 10.191614048660063014 * pow(1.0 - pivot, power)) *
                 pow(max((t - pivot) / (1.0 - pivot), 0.0), vec3(power));
    vec3 a = mix(above, below, lessThan(t, vec3(pivot)));
    vec3 encoded = max(0.48943708957387834110 + 2.4 * (t - pivot) / pow(1.0 + a, vec3(1.0 / power)), 0.0);
    return clamp(outset * pow(encoded, vec3(2.4)), 0.0, 1.0);
}

// Hable 2010 Uncharted 2 curve, normalised by its value at the white point 11.2.
vec3 hableCurve(vec3 x)
{
    const float A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
    return (x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F) - E / F;
}
vec3 hable(vec3 x)
{
    return clamp(hableCurve(x) / hableCurve(vec3(11.2)).r, 0.0, 1.0);
}

// C++ twin: tonemap::apply() (GLSL has no namespace; the tonemapper is a TONEMAP_* define here).
vec3 tonemap(vec3 x, float whitePoint)
{
#if defined(TONEMAP_LINEAR)
    return clamp(x, 0.0, 1.0);
#elif defined(TONEMAP_REINHARD)
    return clamp(x / (1.0 + x), 0.0, 1.0);
#elif defined(TONEMAP_REINHARD_EXTENDED)
    float w = max(whitePoint, 1e-3);
    return clamp(x * (1.0 + x / (w * w)) / (1.0 + x), 0.0, 1.0);
#elif defined(TONEMAP_ACES_NARKOWICZ)
    return acesNarkowicz(x);
#elif defined(TONEMAP_ACES_NARKOWICZ_PRE_EXPOSED)
    return acesNarkowicz(0.6 * x);
#elif defined(TONEMAP_ACES_HILL)
    return acesHill(x);
#elif defined(TONEMAP_PBR_NEUTRAL)
    return pbrNeutral(x);
#elif defined(TONEMAP_AGX)
    return agx(x);
#elif defined(TONEMAP_HABLE)
    return hable(x);
#elif defined(USE_OCIO)
    // The OCIO view replaces the tonemapper; this is never called.
    return x;
#else
#error "display/tonemap.glsl: define one TONEMAP_* (or USE_OCIO)"
#endif
}
