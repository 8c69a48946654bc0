// The thin-film Fresnel of KHR_materials_iridescence (Belcour & Barla 2017, as the glTF appendix and
// the Khronos Sample Viewer evaluate it; docs/lobe-iridescence.md). Plain functions: the real-time lobe
// (pbr/iridescence.glsl) and the reference mode's estimator both call them.
// C++ twins: renderer/math/iridescence.h and iridescent_lobe.h (iridescenceFresnel), same function names.
#include "common/constants.glsl"

// Below this thickness (nm) the film's IOR fades toward the outside's (kIridescenceFadeThickness).
const float IRIDESCENCE_FADE_THICKNESS = 30.0;

// The XYZ sensitivities' Gaussian Fourier fit at optical path difference opdNm, phase-shifted per
// component, in linear Rec.709.
vec3 evalSensitivity(float opdNm, vec3 shift)
{
    float phase = TWO_PI * opdNm * 1.0e-9;
    vec3 amplitude = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
    vec3 mean = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
    vec3 variance = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
    vec3 xyz = amplitude * sqrt(TWO_PI * variance) * cos(mean * phase + shift) * exp(-phase * phase * variance);
    xyz.x += 9.7470e-14 * sqrt(TWO_PI * 4.5282e+09) * cos(2.2399e+06 * phase + shift.x) *
             exp(-4.5282e+09 * phase * phase);
    xyz /= 1.0685e-7;
    // XYZ -> linear Rec.709 (D65); GLSL's mat3 takes columns.
    const mat3 XYZ_TO_REC709 = mat3(3.2404542, -0.9692660, 0.0556434,
                                    -1.5371385, 1.8760108, -0.2040259,
                                    -0.4985314, 0.0415560, 1.0572252);
    return XYZ_TO_REC709 * xyz;
}

float iridescenceSchlick(float f0, float cosTheta)
{
    float x = clamp(1.0 - cosTheta, 0.0, 1.0);
    float x2 = x * x;
    return f0 + (1.0 - f0) * (x2 * x2 * x);
}

vec3 iridescenceSchlick(vec3 f0, float cosTheta)
{
    float x = clamp(1.0 - cosTheta, 0.0, 1.0);
    float x2 = x * x;
    return f0 + (1.0 - f0) * (x2 * x2 * x);
}

// The thin-film Fresnel in linear Rec.709, clamped to [0, 1] per channel. Air-like outsideIor over a film of
// filmIor and thicknessNm over a base of normal-incidence reflectance baseF0 (its IOR per channel).
vec3 evalIridescence(float outsideIor, float filmIor, float cosTheta1, float thicknessNm, vec3 baseF0)
{
    cosTheta1 = clamp(cosTheta1, 0.0, 1.0);
    thicknessNm = max(thicknessNm, 0.0);
    float eta2 = mix(outsideIor, filmIor, smoothstep(0.0, IRIDESCENCE_FADE_THICKNESS, thicknessNm));
    float ratio = outsideIor / eta2;
    float cosTheta2Sq = 1.0 - ratio * ratio * (1.0 - cosTheta1 * cosTheta1);
    if (cosTheta2Sq < 0.0)
        return vec3(1.0); // total internal reflection
    float cosTheta2 = sqrt(cosTheta2Sq);

    float r0 = (eta2 - outsideIor) / (eta2 + outsideIor);
    float r12 = iridescenceSchlick(r0 * r0, cosTheta1);
    float t121 = 1.0 - r12;
    float phi12 = eta2 < outsideIor ? PI : 0.0;
    float phi21 = PI - phi12;

    vec3 sqrtBaseF0 = sqrt(clamp(baseF0, 0.0, 0.9999)); // a perfect mirror has no finite IOR
    vec3 baseIor = (1.0 + sqrtBaseF0) / (1.0 - sqrtBaseF0);
    vec3 r1 = (baseIor - eta2) / (baseIor + eta2);
    vec3 r23 = iridescenceSchlick(r1 * r1, cosTheta2);
    vec3 phi23 = vec3(lessThan(baseIor, vec3(eta2))) * PI;

    float opd = 2.0 * eta2 * thicknessNm * cosTheta2;
    vec3 phi = vec3(phi21) + phi23;
    vec3 r123 = clamp(r12 * r23, 1e-5, 0.9999);
    vec3 sqrtR123 = sqrt(r123);
    vec3 rs = t121 * t121 * r23 / (1.0 - r123);
    vec3 result = r12 + rs;
    vec3 cm = (rs - t121) * sqrtR123;
    result += cm * 2.0 * evalSensitivity(opd, phi);
    cm *= sqrtR123;
    result += cm * 2.0 * evalSensitivity(2.0 * opd, 2.0 * phi);
    return clamp(result, 0.0, 1.0);
}

// The film's Fresnel over a base of (f0, f90): the specular weight (f90) divided out of F0 and applied after.
vec3 iridescenceFresnel(vec3 f0, vec3 f90, float filmIor, float thicknessNm, float cosTheta)
{
    vec3 weight = max(f90, vec3(1e-4));
    return evalIridescence(1.0, filmIor, cosTheta, thicknessNm, min(f0 / weight, vec3(1.0))) * f90;
}

// F0 from a Fresnel value at cosTheta by inverting Schlick with this F90 (the C++ twin's schlickToF0).
vec3 schlickToF0(vec3 f, vec3 f90, float cosTheta)
{
    float x = clamp(1.0 - cosTheta, 0.0, 1.0);
    float x2 = x * x;
    float x5 = min(x2 * x2 * x, 0.9999);
    return (f - f90 * x5) / (1.0 - x5);
}
