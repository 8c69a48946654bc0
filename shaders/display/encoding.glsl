// Display encodings and the diagnostic views. Twin of renderer/math/tonemap.cpp, same function names;
// encodeDisplay() and clippingIndicator() are steps of tonemap::displayPixel() there.

const int ENCODING_NONE = 0;
const int ENCODING_SRGB = 1;
const int ENCODING_GAMMA = 2;

const int VIEW_IMAGE = 0;
const int VIEW_FALSE_COLOUR = 1;
const int VIEW_CLIPPING = 2;

// IEC 61966-2-1 piecewise. Above the linear toe the curve 1.055 x^(1/2.4) - 0.055 is a degree-6
// polynomial in x^(1/4) (two square roots) instead of pow(): within 1.5e-6 of the exact curve on
// [0.0031308, 1] (0.0004 of an 8-bit step, 0.1 of a 16-bit one), exactly 1 at 1, increasing
// (tests/renderer/test_display_pass.cpp holds the GPU to it). pow() is log2 and exp2 polynomials
// on a software GPU, three per pixel (measured: docs/performance.md).
// renderer/math/tonemap.cpp, the CPU twin, evaluates the exact curve. The polynomial is summed in
// Estrin's scheme (pairs of terms, then t^2 and t^4) rather than Horner's: three multiply-adds deep
// instead of six, a shorter chain after the two square roots (measured: docs/performance.md).
vec3 encodeSrgb(vec3 linear)
{
    vec3 x = clamp(linear, 0.0, 1.0);
    vec3 t = sqrt(sqrt(x));
    vec3 t2 = t * t;
    vec3 t4 = t2 * t2;
    vec3 curve = (0.1401712793 * t - 0.0595902262) + t2 * (-0.8453249926 * t + 1.363000234) +
                 t4 * (0.06601519421 * t2 - 0.3107600997 * t + 0.6464886108);
    return mix(curve, 12.92 * x, lessThanEqual(x, vec3(0.0031308)));
}

vec3 encodeGamma(vec3 linear, float gamma)
{
    return pow(clamp(linear, 0.0, 1.0), vec3(1.0 / clamp(gamma, 1.0, 2.2)));
}

vec3 encodeDisplay(vec3 linear, int encoding, float gamma)
{
    if (encoding == ENCODING_SRGB)
        return encodeSrgb(linear);
    if (encoding == ENCODING_GAMMA)
        return encodeGamma(linear, gamma);
    return linear;
}

// One band per stop of Rec.709 luminance around middle grey 0.18, -5 .. +5.
// C++ twin: tonemap::falseColourPalette(tonemap::falseColourStop(exposed)).
vec3 falseColour(vec3 exposed)
{
    const vec3 palette[11] = vec3[11](vec3(0.30, 0.00, 0.50), vec3(0.00, 0.00, 1.00), vec3(0.00, 0.45, 1.00),
                                      vec3(0.00, 0.75, 0.75), vec3(0.00, 0.55, 0.20), vec3(0.50, 0.50, 0.50),
                                      vec3(0.60, 0.90, 0.20), vec3(1.00, 1.00, 0.00), vec3(1.00, 0.60, 0.00),
                                      vec3(1.00, 0.00, 0.00), vec3(1.00, 1.00, 1.00));
    float y = dot(exposed, vec3(0.2126, 0.7152, 0.0722));
    float stops = y > 0.0 ? clamp(floor(log2(y / 0.18) + 0.5), -5.0, 5.0) : -5.0;
    return palette[int(stops) + 5];
}

// Magenta where any channel encodes to 255, blue where all encode to 0; else `otherwise`.
vec3 clippingIndicator(vec3 encoded, vec3 otherwise)
{
    if (any(greaterThanEqual(encoded, vec3(254.5 / 255.0))))
        return vec3(1.0, 0.0, 1.0);
    if (all(lessThan(encoded, vec3(0.5 / 255.0))))
        return vec3(0.0, 0.0, 1.0);
    return otherwise;
}
