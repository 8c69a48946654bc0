#include "math/iridescence.h"

#include "math/constants.h"

#include <algorithm>
#include <cmath>

namespace lookbench::brdf {

namespace {

double schlick(double f0, double cosTheta)
{
    const double x = std::clamp(1.0 - cosTheta, 0.0, 1.0);
    return f0 + (1.0 - f0) * x * x * x * x * x;
}

double iorToF0(double transmitted, double incident)
{
    const double r = (transmitted - incident) / (transmitted + incident);
    return r * r;
}

// The IOR of a dielectric under air with this F0 (F0 clamped below 1: a perfect mirror has no finite IOR).
double f0ToIor(double f0)
{
    const double s = std::sqrt(std::clamp(f0, 0.0, 0.9999));
    return (1.0 + s) / (1.0 - s);
}

double smoothstep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

} // namespace

glm::dvec3 evalSensitivity(double opdNm, const glm::dvec3& shift)
{
    // Gaussian fits of X, Y, Z in Fourier space (Belcour & Barla 2017, supplemental): amplitude, mean
    // and variance of each; X has a second lobe. Normalised by the Y integral (1.0685e-7).
    const double phase = kTwoPi * opdNm * 1.0e-9;
    const glm::dvec3 amplitude(5.4856e-13, 4.4201e-13, 5.2481e-13);
    const glm::dvec3 mean(1.6810e+06, 1.7953e+06, 2.2084e+06);
    const glm::dvec3 variance(4.3278e+09, 9.3046e+09, 6.6121e+09);
    glm::dvec3 xyz;
    for (int c = 0; c < 3; ++c)
        xyz[c] = amplitude[c] * std::sqrt(kTwoPi * variance[c]) * std::cos(mean[c] * phase + shift[c]) *
                 std::exp(-phase * phase * variance[c]);
    xyz.x += 9.7470e-14 * std::sqrt(kTwoPi * 4.5282e+09) * std::cos(2.2399e+06 * phase + shift.x) *
             std::exp(-4.5282e+09 * phase * phase);
    xyz /= 1.0685e-7;
    // XYZ -> linear Rec.709 (D65).
    return {3.2404542 * xyz.x - 1.5371385 * xyz.y - 0.4985314 * xyz.z,
            -0.9692660 * xyz.x + 1.8760108 * xyz.y + 0.0415560 * xyz.z,
            0.0556434 * xyz.x - 0.2040259 * xyz.y + 1.0572252 * xyz.z};
}

glm::dvec3 evalIridescence(double outsideIor, double filmIor, double cosTheta1, double thicknessNm,
                           const glm::dvec3& baseF0)
{
    cosTheta1 = std::clamp(cosTheta1, 0.0, 1.0);
    thicknessNm = std::max(thicknessNm, 0.0);
    // No film at zero thickness: its IOR becomes the outside's, so the first interface vanishes.
    const double eta2 = outsideIor + (filmIor - outsideIor) * smoothstep(0.0, kIridescenceFadeThickness, thicknessNm);
    // Snell into the film; total internal reflection (a film of lower IOR at grazing view) reflects all.
    const double sinTheta2Sq = (outsideIor / eta2) * (outsideIor / eta2) * (1.0 - cosTheta1 * cosTheta1);
    const double cosTheta2Sq = 1.0 - sinTheta2Sq;
    if (cosTheta2Sq < 0.0)
        return glm::dvec3(1.0);
    const double cosTheta2 = std::sqrt(cosTheta2Sq);

    // Outside -> film: reflectance, its round trip's transmittance, and the phase of the reflection
    // (pi off a denser medium, seen from the film side as phi21 = pi - phi12).
    const double r12 = schlick(iorToF0(eta2, outsideIor), cosTheta1);
    const double t121 = 1.0 - r12;
    const double phi12 = eta2 < outsideIor ? kPi : 0.0;
    const double phi21 = kPi - phi12;

    // Film -> base, per channel: its reflectance and phase (pi where the base is the rarer medium).
    glm::dvec3 r23, phi23;
    for (int c = 0; c < 3; ++c) {
        const double baseIor = f0ToIor(baseF0[c]);
        r23[c] = schlick(iorToF0(baseIor, eta2), cosTheta2);
        phi23[c] = baseIor < eta2 ? kPi : 0.0;
    }
    const double opd = 2.0 * eta2 * thicknessNm * cosTheta2; // optical path difference of one round trip
    const glm::dvec3 phi = glm::dvec3(phi21) + phi23;
    const glm::dvec3 r123 = glm::clamp(r12 * r23, 1e-5, 0.9999);
    const glm::dvec3 rs = t121 * t121 * r23 / (1.0 - r123);
    glm::dvec3 result = r12 + rs; // C0, the mean of the Airy series
    // The harmonics. As the Sample Viewer, the phase vector shifts X, Y and Z (the three agree on
    // every base whose channels all lie on one side of the film's IOR).
    glm::dvec3 cm = rs - t121;
    for (int m = 1; m <= 2; ++m) {
        cm *= glm::sqrt(r123);
        result += cm * 2.0 * evalSensitivity(m * opd, double(m) * phi);
    }
    return glm::clamp(result, 0.0, 1.0);
}

glm::dvec3 schlickToF0(const glm::dvec3& f, const glm::dvec3& f90, double cosTheta)
{
    const double x = std::clamp(1.0 - cosTheta, 0.0, 1.0);
    const double x5 = std::min(x * x * x * x * x, 0.9999);
    return (f - f90 * x5) / (1.0 - x5);
}

} // namespace lookbench::brdf
