#pragma once
// Bump mapping from a height map (CPU reference of shaders/pbr/bump.glsl, same names): where a
// material has a height map and no normal map, the shading normal comes from the height map's
// gradient, as in Substance, Marmoset and Blender. The height field is depth-scaled like the
// parallax march (CONVENTIONS.md: height 1 is the top; `depthScale` = Material::parallaxScale, UV
// units of depth per unit of height), so the bumps lean the way the parallax moves the texture, and
// `strength` (Material::normalStrength, otherwise unused without a normal map) scales the slope.
//
// Tangent space as the normal map's: x along T (+u), y along B (the image's top, -v), z along N.
// H(u, v) = depthScale * h(u, v); the surface z = H has the normal (-dH/du, -dH/dy, 1) with y = -v,
// so n = normalize(-s dH/du, s dH/dv, 1). The gradient is a central difference one texel wide.

#include <glm/glm.hpp>

#include <functional>

namespace lookbench {

// `heightAt(uv)`: the height map (0..1) filtered at uv (bilinear, wrapping, as the GPU samples it);
// `texelSize` = 1 / (map width, map height).
glm::vec3 bumpNormalTangentSpace(const std::function<float(glm::vec2)>& heightAt, glm::vec2 uv, glm::vec2 texelSize,
                                 float depthScale, float strength);

// The shorter of dP/du and dP/dv over the longer, from a pixel's screen-space derivatives of position
// and UV (shaders/pbr/tangent_frame.glsl, same name): 1 for a square mapping, 0.5 on a UV sphere's
// equator, 2 sin(theta) near its poles. A degenerate UV footprint counts as isotropic (1).
float uvIsotropy(glm::vec3 dpdx, glm::vec3 dpdy, glm::vec2 duvdx, glm::vec2 duvdy);

// The share of the height map's effect (parallax, bump) kept at `isotropy`: smoothstep(0.1, 0.35, .),
// so that where a mapping squeezes a texture row into a point (a UV sphere's poles) its crevices do
// not converge into a black spot.
float heightEffectAtIsotropy(float isotropy);

} // namespace lookbench
