// Everything the lighting needs about the surface at one pixel, filled step by step from the
// material uniforms and maps (Khronos sample viewer's MaterialInfo).
#include "common/constants.glsl"

// Shading clamps perceptual roughness here (renderer/math/constants.h kMinShadingRoughness) so GGX
// never degenerates into a delta lobe; the LUT and the prefilter themselves cover roughness 0.
const float MIN_SHADING_ROUGHNESS = 0.03;

struct MaterialInfo {
    vec3 baseColor;
    float opacity;
    float metallic;
    float perceptualRoughness; // clamped to MIN_SHADING_ROUGHNESS
    float alphaRoughness;      // perceptualRoughness^2, the GGX alpha
    vec3 f0;
    vec3 diffuseColor;         // baseColor * (1 - metallic)
    float ao;
    float specularOcclusion;
    vec3 emissive;
    float ior;
    float transmission;
};

MaterialInfo getBaseMaterialInfo(vec2 uv)
{
    MaterialInfo m;
    vec4 base = uBaseColorFactor;
#ifdef HAS_BASE_COLOR_MAP
    base *= texture(uBaseColorMap, uv);
#endif
    m.baseColor = base.rgb;
    m.opacity = base.a;
    m.metallic = uSurface.x;
    float roughness = uSurface.y;
    m.ao = 1.0;
#ifdef HAS_ORM_MAP
    vec3 orm = texture(uOrmMap, uv).rgb;
    m.ao = mix(1.0, orm.r, uSurface.z);
    roughness *= orm.g;
    m.metallic *= orm.b;
#endif
    m.metallic = clamp(m.metallic, 0.0, 1.0);
    m.perceptualRoughness = clamp(roughness, MIN_SHADING_ROUGHNESS, 1.0);
    m.alphaRoughness = m.perceptualRoughness * m.perceptualRoughness;
    m.ior = max(uOptics.x, 1.0);
    float r0 = (m.ior - 1.0) / (m.ior + 1.0);
    m.f0 = mix(vec3(r0 * r0), m.baseColor, m.metallic);
    m.diffuseColor = m.baseColor * (1.0 - m.metallic);
    m.specularOcclusion = uOptics.z;
    m.transmission = clamp(uOptics.y, 0.0, 1.0) * (1.0 - m.metallic);
    m.emissive = uEmissive.rgb;
#ifdef HAS_EMISSIVE_MAP
    m.emissive *= texture(uEmissiveMap, uv).rgb;
#endif
    return m;
}
