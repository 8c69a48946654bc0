#pragma once
// CPU reference of the split-sum BRDF LUT (Karis 2013). For N = +Z and V at angle acos(NdotV):
//   A = integral of (1 - Fc) f cos,  B = integral of Fc f cos,  f = D G / (4 NdotV NdotL) (F factored out),
// with Fc = (1 - VdotH)^5 and G = Smith-Schlick-GGX, k = alpha / 2 (CONVENTIONS.md).
//
// Two estimators of the same integral:
//  - GGX importance sampling of half vectors (Karis' original): weight G VdotH / (NdotH NdotV). Its
//    variance explodes at grazing NdotV (1024 samples: ~2e-2 error at NdotV = 0.004), so it is kept
//    only as the independent brute-force reference (2^18 samples) and for the report's comparison.
//  - Visible-normal sampling (Heitz 2018): weight G / G1_ggx(V), bounded, so 1024 samples land within
//    ~1e-3 of the 2^18-sample reference everywhere. This is the default for the GPU pass and the table.
// shaders/ibl/brdf_lut.comp.glsl computes the same sums with the same Hammersley points.

#include <glm/glm.hpp>

#include <functional>
#include <vector>

namespace lookbench {

enum class BrdfLutSampling { VisibleNormals, HalfVectors };

// (A, B) for one (NdotV, roughness) with `samples` Hammersley points. NdotV is clamped to >= 1e-4.
glm::dvec2 integrateBrdfLut(double NdotV, double roughness, unsigned samples,
                            BrdfLutSampling sampling = BrdfLutSampling::VisibleNormals);

// GGX visible normal for view V (tangent space, +Z up) from uniform xi (Heitz 2018, JCGT 7(4)).
// GLSL twin: sampleGgxVisibleNormal() in shaders/common/sampling.glsl.
glm::dvec3 sampleGgxVisibleNormal(const glm::dvec3& V, double alpha, const glm::dvec2& xi);
// Exact Smith G1 of GGX, the normalisation of the visible-normal distribution.
// GLSL twin: smithG1Ggx() in shaders/common/brdf.glsl.
double smithG1Ggx(double NdotV, double alpha);

// Texel centre coordinates of a size x size LUT in GPU layout (s = NdotV, t = roughness).
inline double brdfLutNdotV(int x, int size) { return (x + 0.5) / size; }
inline double brdfLutRoughness(int y, int size) { return (y + 0.5) / size; }

// Defaults of the table embedded at build time and of the GPU pass.
constexpr int kBrdfLutSize = 128;
constexpr unsigned kBrdfLutSamples = 1024;

// Runs row(y) for every y in [0, size) on all cores: a table's rows are independent.
void forEachLutRowInParallel(int size, const std::function<void(int row)>& row);

// The whole table in GPU layout: index (y * size + x) * 2 holds A, + 1 holds B. Uses all cores.
std::vector<float> computeBrdfLut(int size, unsigned samples,
                                  BrdfLutSampling sampling = BrdfLutSampling::VisibleNormals);

} // namespace lookbench
