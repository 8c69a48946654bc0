// Bump mapping from the height map where the material has no normal map (HEIGHT_AS_BUMP), as other
// look-dev tools shade a height map. C++ twin and derivation: renderer/math/bump.h. The slope is the
// parallax depth scale (uParallax.x) times the height gradient, scaled by the normal strength
// (uSurface.w) and by `effect` (heightEffectAtIsotropy(), 0 at a sphere's poles), from a central
// difference one texel wide. textureGrad with the pixel's own UV
// derivatives: the same mip as the surface's other maps, so bumps fade with distance instead of
// aliasing.

vec3 bumpNormalTangentSpace(vec2 uv, vec2 uvDx, vec2 uvDy, float effect)
{
    vec2 texel = 1.0 / vec2(textureSize(uHeightMap, 0));
    float left = textureGrad(uHeightMap, uv - vec2(texel.x, 0.0), uvDx, uvDy).r;
    float right = textureGrad(uHeightMap, uv + vec2(texel.x, 0.0), uvDx, uvDy).r;
    float up = textureGrad(uHeightMap, uv - vec2(0.0, texel.y), uvDx, uvDy).r; // the image's top: smaller v
    float down = textureGrad(uHeightMap, uv + vec2(0.0, texel.y), uvDx, uvDy).r;
    float dHdu = uParallax.x * (right - left) / (2.0 * texel.x);
    float dHdv = uParallax.x * (down - up) / (2.0 * texel.y);
    float strength = uSurface.w * effect;
    return normalize(vec3(-strength * dHdu, strength * dHdv, 1.0));
}
