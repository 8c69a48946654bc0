// Everything the lighting needs about the surface at one pixel, filled step by step from the
// material uniforms and maps (Khronos sample viewer's MaterialInfo).
#include "common/constants.glsl"

// Shading clamps perceptual roughness here (renderer/math/constants.h kMinShadingRoughness) so GGX
// never degenerates into a delta lobe; the LUT and the prefilter themselves cover roughness 0.
const float MIN_SHADING_ROUGHNESS = 0.03;

// Texture slots with their own UV set and transform (UvSlot in renderer/render/gpu_uniforms.h).
const int UV_BASE_COLOR = 0;
const int UV_ORM = 1;
const int UV_NORMAL = 2;
const int UV_EMISSIVE = 3;
const int UV_OCCLUSION = 4;
const int UV_CLEARCOAT = 5;
const int UV_CLEARCOAT_ROUGHNESS = 6;
const int UV_SHEEN_COLOR = 7;
const int UV_SHEEN_ROUGHNESS = 8;
const int UV_SPECULAR = 9;
const int UV_SPECULAR_COLOR = 10;
const int UV_CLEARCOAT_NORMAL = 11;
const int UV_THICKNESS = 12;
const int UV_ANISOTROPY = 13;
const int UV_IRIDESCENCE = 14;
const int UV_IRIDESCENCE_THICKNESS = 15;

#ifdef HAS_UV1
in vec2 vUv1;
#endif

// The UV a slot samples at: `uv` is the interpolated TEXCOORD_0 (already tiled and offset by the
// vertex stage, or displaced by parallax, unless HAS_TEXTURE_TRANSFORMS). With per-slot transforms
// the slot picks its set and applies KHR_texture_transform's T * R * S, stored as two matrix rows.
vec2 slotUv(int slot, vec2 uv)
{
#ifdef HAS_TEXTURE_TRANSFORMS
    vec4 row0 = uUvSlots[2 * slot];
    vec4 row1 = uUvSlots[2 * slot + 1];
#ifdef HAS_UV1
    vec3 p = vec3(row0.w > 0.5 ? vUv1 : uv, 1.0);
#else
    vec3 p = vec3(uv, 1.0);
#endif
    return vec2(dot(row0.xyz, p), dot(row1.xyz, p));
#else
    return uv;
#endif
}

// A vertex tangent frame (T along +u, B toward the image top, i.e. -v, of the untransformed set)
// re-expressed for the normal map's transformed UVs uv' = A uv + t: dP/du' and dP/dv' are the columns
// of [T, -B] A^-1, so T' ~ (a11 T + a10 B) / det A and B' = -dP/dv' ~ (a01 T + a00 B) / det A.
// Lengths of dP/du and dP/dv are taken as equal (only directions are known from the vertex data).
mat3 normalMapFrame(mat3 tbn)
{
#if defined(HAS_TEXTURE_TRANSFORMS) && defined(HAS_NORMAL_MAP)
    vec4 row0 = uUvSlots[2 * UV_NORMAL];
    vec4 row1 = uUvSlots[2 * UV_NORMAL + 1];
    float det = row0.x * row1.y - row0.y * row1.x;
    if (abs(det) < 1e-12)
        return tbn;
    vec3 N = tbn[2];
    vec3 T = (row1.y * tbn[0] + row1.x * tbn[1]) / det;
    vec3 B = (row0.y * tbn[0] + row0.x * tbn[1]) / det;
    T = T - N * dot(N, T);
    float lenT = length(T);
    if (lenT < 1e-12)
        return tbn;
    T /= lenT;
    vec3 Bo = cross(N, T);
    return mat3(T, dot(Bo, B) < 0.0 ? -Bo : Bo, N);
#else
    return tbn;
#endif
}

struct MaterialInfo {
    vec3 baseColor;
    float opacity;
    float metallic;
    float perceptualRoughness; // clamped to MIN_SHADING_ROUGHNESS
    float alphaRoughness;      // perceptualRoughness^2, the GGX alpha
    vec3 f0;
    vec3 f90;                  // 1, or the dielectric specular weight (MATERIAL_SPECULAR)
    vec3 diffuseColor;         // baseColor * (1 - metallic)
    float ao;
    float specularOcclusion;
    vec3 emissive;
    float ior;
    float transmission;
#ifdef MATERIAL_VOLUME
    float thickness;           // mesh units (KHR_materials_volume): factor times the map's G
#endif
#ifdef MATERIAL_ANISOTROPY
    // Filled by withAnisotropy() (pbr/anisotropy.glsl) once the shading normal is known.
    vec3 anisotropicT;         // the anisotropy direction, unit, perpendicular to the shading normal
    vec3 anisotropicB;         // N x T
    float anisotropyStrength;  // [0, 1], the factor times the map's blue
#endif
#ifdef MATERIAL_IRIDESCENCE
    float iridescenceFactor;    // [0, 1], the factor times the map's R; 0 on a film of zero thickness
    float iridescenceIor;       // the film's
    float iridescenceThickness; // nm, minimum..maximum by the thickness map's G
    vec3 iridescenceFresnel;    // the film's Fresnel at NdotV, filled by withIridescence() (pbr/iridescence.glsl)
#endif
};

MaterialInfo getBaseMaterialInfo(vec2 uv)
{
    MaterialInfo m;
    vec4 base = uBaseColorFactor;
#ifdef HAS_BASE_COLOR_MAP
    base *= texture(uBaseColorMap, slotUv(UV_BASE_COLOR, uv));
#endif
    m.baseColor = base.rgb;
    m.opacity = base.a;
    m.metallic = uSurface.x;
    float roughness = uSurface.y;
    m.ao = 1.0;
#ifdef HAS_ORM_MAP
    vec3 orm = texture(uOrmMap, slotUv(UV_ORM, uv)).rgb;
#ifndef HAS_OCCLUSION_MAP
    m.ao = mix(1.0, orm.r, uSurface.z);
#endif
    roughness *= orm.g;
    m.metallic *= orm.b;
#endif
#ifdef HAS_OCCLUSION_MAP
    // glTF: occlusion = 1 + strength * (R - 1), from its own image or UVs.
    m.ao = mix(1.0, texture(uOcclusionMap, slotUv(UV_OCCLUSION, uv)).r, uSurface.z);
#endif
    m.metallic = clamp(m.metallic, 0.0, 1.0);
    m.perceptualRoughness = clamp(roughness, MIN_SHADING_ROUGHNESS, 1.0);
    m.alphaRoughness = m.perceptualRoughness * m.perceptualRoughness;
    m.ior = max(uOptics.x, 1.0);
    m.f0 = mix(vec3(uOptics.w), m.baseColor, m.metallic); // uOptics.w = ((IOR - 1) / (IOR + 1))^2
    m.f90 = vec3(1.0);
#ifdef MATERIAL_SPECULAR
    // KHR_materials_specular (docs/lobe-specular.md): the dielectric's F0 tinted and weighted, F90
    // weighted; each factor times its texture (white when the slot is empty), brdf::dielectricSpecular().
    float specularWeight = uSpecular.a * texture(uSpecularMap, slotUv(UV_SPECULAR, uv)).a;
    vec3 specularTint = uSpecular.rgb * texture(uSpecularColorMap, slotUv(UV_SPECULAR_COLOR, uv)).rgb;
    m.f0 = mix(min(specularTint, vec3(1.0)) * specularWeight, m.baseColor, m.metallic);
    m.f90 = mix(vec3(specularWeight), vec3(1.0), m.metallic);
#endif
    m.diffuseColor = m.baseColor * (1.0 - m.metallic);
    m.specularOcclusion = uOptics.z;
    m.transmission = clamp(uOptics.y, 0.0, 1.0) * (1.0 - m.metallic);
    m.emissive = uEmissive.rgb;
#ifdef HAS_EMISSIVE_MAP
    m.emissive *= texture(uEmissiveMap, slotUv(UV_EMISSIVE, uv)).rgb;
#endif
#ifdef MATERIAL_VOLUME
    m.thickness = uVolume.a;
#ifdef HAS_THICKNESS_MAP
    m.thickness *= texture(uThicknessMap, slotUv(UV_THICKNESS, uv)).g;
#endif
#endif
#ifdef MATERIAL_IRIDESCENCE
    // KHR_materials_iridescence: factor x R, thickness = mix(minimum, maximum, G) (the maximum without a
    // map: its empty slot reads white); no film at zero thickness.
    m.iridescenceIor = uIridescence.y;
    m.iridescenceThickness = mix(uIridescence.z, uIridescence.w, texture(uIridescenceThicknessMap, slotUv(UV_IRIDESCENCE_THICKNESS, uv)).g);
    m.iridescenceFactor = m.iridescenceThickness > 0.0 ? clamp(uIridescence.x * texture(uIridescenceMap, slotUv(UV_IRIDESCENCE, uv)).r, 0.0, 1.0) : 0.0;
    m.iridescenceFresnel = m.f0;
#endif
    return m;
}
