#pragma once

namespace lookbench {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kInvPi = 1.0 / kPi;
// Shading clamps perceptual roughness to this to avoid a delta lobe (CONVENTIONS.md). The LUT and the
// prefilter still cover roughness 0 exactly.
constexpr float kMinShadingRoughness = 0.03f;
} // namespace lookbench
