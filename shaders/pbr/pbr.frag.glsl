// Main fragment stage of the PBR program. The pieces live in the included files; which of them are
// compiled is decided by the permutation (renderer/scene/shader_key.h), never at run time.
#include "scene/frame_uniforms.glsl"
#include "pbr/material_uniforms.glsl"
#include "pbr/material_info.glsl"
#include "pbr/ibl.glsl"
#include "pbr/multiscatter.glsl"
#include "pbr/punctual.glsl"
// Plain functions, here and not with the lobes: the reference estimator needs fresnelSchlick90 too.
#include "common/layered_brdf.glsl"
// Plain functions too (the reference estimator's anisotropic lobe uses them).
#include "common/anisotropic_brdf.glsl"
#ifdef MATERIAL_ANISOTROPY
#include "pbr/anisotropy.glsl"
#endif
// Plain functions (the reference estimator evaluates the thin film per sample).
#include "common/iridescence.glsl"
// Unconditionally and before the blocks below (its functions are compiled under SAMPLED_SPECULAR_IBL
// only): an include in a disabled block would swallow the later includes of the same files.
#include "pbr/sampled_specular.glsl"
#ifdef MATERIAL_IRIDESCENCE
#include "pbr/iridescence.glsl"
#endif
#if defined(MATERIAL_CLEARCOAT) || defined(MATERIAL_SHEEN)
#include "pbr/layers.glsl"
#endif
#if defined(HAS_NORMAL_MAP) || defined(HAS_HEIGHT_MAP) || defined(HAS_CLEARCOAT_NORMAL_MAP) || \
    defined(MATERIAL_ANISOTROPY)
#include "pbr/tangent_frame.glsl"
#endif
#ifdef HAS_HEIGHT_MAP
#include "pbr/parallax.glsl"
#endif
#ifdef MATERIAL_VOLUME
#include "pbr/volume.glsl"
#endif
#ifdef HEIGHT_AS_BUMP
#include "pbr/bump.glsl"
#endif
#ifdef REFERENCE_IBL
// Last, and only here: files are included once per program, so an include inside a disabled block
// would swallow a later file's include of the same dependency.
#include "reference/environment_estimator.glsl"
#endif
#if defined(USE_POINT_SHADOWS) && !defined(REFERENCE_IBL)
#include "pbr/shadows.glsl"
#endif
#if defined(USE_CONTACT_OCCLUSION) && !defined(REFERENCE_IBL)
#include "pbr/contact_occlusion.glsl"
#endif
#ifdef USE_SHADOW_CATCHER
#include "pbr/shadow_catcher.glsl"
#endif
#if defined(USE_MODEL_OCCLUSION) && !defined(REFERENCE_IBL)
#include "pbr/model_occlusion.glsl"
#endif
#if defined(USE_SUN_LIGHT) && !defined(REFERENCE_IBL)
// The HDRI's sun split off as a directional light (issue 22); sun_shadows.glsl needs it first.
#include "pbr/sun_light.glsl"
#endif
#if defined(USE_SUN_SHADOWS) && !defined(REFERENCE_IBL)
#include "pbr/sun_shadows.glsl"
#endif
#if defined(USE_SUN_LIGHT) && !defined(REFERENCE_IBL) && (defined(MATERIAL_CLEARCOAT) || defined(MATERIAL_SHEEN))
#include "pbr/sun_layers.glsl"
#endif
#if defined(REFERENCE_IBL) && (defined(MATERIAL_CLEARCOAT) || defined(MATERIAL_SHEEN))
// After the estimator, whose includes are all it needs (none of its own to swallow).
#include "reference/layered_bsdf.glsl"
#endif
#include "display/direct_display.glsl"
#if defined(DIRECT_DISPLAY) && (defined(ALPHA_BLEND) || defined(REFERENCE_IBL) || defined(USE_SHADOW_CATCHER))
#error "pbr.frag.glsl: blending and the reference estimate need the HDR target, not DIRECT_DISPLAY"
#endif

#ifndef EXTRA_POINT_LIGHTS
#define EXTRA_POINT_LIGHTS 0
#endif

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;
#ifdef HAS_VERTEX_TANGENTS
in vec4 vTangent;
#endif

layout(location = 0) out vec4 outColor;

void main()
{
    vec3 N = normalize(vNormal);
#ifdef DOUBLE_SIDED
    if (!gl_FrontFacing)
        N = -N;
#endif
    vec3 V = normalize(uCameraPosition.xyz - vWorldPosition);
    vec2 uv = vUv;

#if defined(HAS_NORMAL_MAP) || defined(HAS_HEIGHT_MAP) || defined(HAS_CLEARCOAT_NORMAL_MAP) || \
    defined(MATERIAL_ANISOTROPY)
#ifdef HAS_VERTEX_TANGENTS
    mat3 tbn = normalMapFrame(tangentFrame(N, vWorldPosition, uv, vTangent));
#else
    mat3 tbn = tangentFrame(N, vWorldPosition, slotUv(UV_NORMAL, uv));
#endif
#endif

#ifdef HAS_HEIGHT_MAP
    vec3 viewTs = vec3(dot(V, tbn[0]), dot(V, tbn[1]), dot(V, tbn[2]));
    vec2 uvDx = dFdx(uv), uvDy = dFdy(uv);
    float hitDepth = 0.0;
    // Faded out where the UV mapping collapses (a sphere's poles): tangent_frame.glsl.
    float heightEffect = heightEffectAtIsotropy(uvIsotropy(dFdx(vWorldPosition), dFdy(vWorldPosition), uvDx, uvDy));
    uv = mix(uv, parallaxOcclusionUv(uv, viewTs, hitDepth), heightEffect);
    hitDepth *= heightEffect;
#endif

    MaterialInfo m = getBaseMaterialInfo(uv);
#ifdef ALPHA_MASK
    if (m.opacity < uEmissive.w)
        discard;
#endif

#ifdef MATERIAL_CLEARCOAT
    // The coat follows the geometric normal, not the base's normal map (KHR_materials_clearcoat),
    // unless it has a map of its own.
    vec3 Nc = N;
#ifdef HAS_CLEARCOAT_NORMAL_MAP
    vec3 ncTs = texture(uClearcoatNormalMap, slotUv(UV_CLEARCOAT_NORMAL, uv)).xyz * 2.0 - 1.0;
    ncTs.y *= uParallax.w;
    ncTs.xy *= uClearcoat.z;
    Nc = normalize(tbn * ncTs);
#endif
#endif
#ifdef HAS_NORMAL_MAP
    vec3 nTs = texture(uNormalMap, slotUv(UV_NORMAL, uv)).xyz * 2.0 - 1.0;
    nTs.y *= uParallax.w; // -1 for DirectX-convention maps (green down)
    nTs.xy *= uSurface.w;
    N = normalize(tbn * nTs);
#endif
#ifdef HEIGHT_AS_BUMP
    N = normalize(tbn * bumpNormalTangentSpace(uv, uvDx, uvDy, heightEffect)); // no normal map: the height as bump
#endif

    float NdotV = clamp(dot(N, V), 1e-4, 1.0);
#ifdef MATERIAL_ANISOTROPY
    // The tangent frame's T and B, Gram-Schmidt against the shading normal; the LUT at the lobe's
    // stand-in roughness (energy compensation and split-sum weights, docs/lobe-anisotropy.md).
    m = withAnisotropy(m, tbn, N, uv);
    vec2 lut = brdfLut(NdotV, anisotropicLutRoughness(m.alphaRoughness, m.anisotropyStrength));
#else
    vec2 lut = brdfLut(NdotV, m.perceptualRoughness);
#endif
#ifdef MATERIAL_IRIDESCENCE
    m = withIridescence(m, NdotV); // the thin film's Fresnel, once per pixel (docs/lobe-iridescence.md)
#endif
    vec3 color = vec3(0.0);
#if defined(MATERIAL_CLEARCOAT) || defined(MATERIAL_SHEEN)
#ifndef MATERIAL_CLEARCOAT
    vec3 Nc = N;
#endif
    LayerInfo layers = layerInfo(N, Nc, V, NdotV, uv);
    vec3 sheenLight = vec3(0.0), coatLight = vec3(0.0); // each lobe's own light, before composeLayers
#endif

#if defined(USE_IBL) && defined(REFERENCE_IBL)
    color += referenceEnvironmentLighting(m, vWorldPosition, N, V, NdotV, directEnergyCompensation(m.f0, lut));
#if defined(MATERIAL_CLEARCOAT) || defined(MATERIAL_SHEEN)
    referenceLayerLighting(m, layers, vWorldPosition, N, V, sheenLight, coatLight);
#endif
#elif defined(USE_IBL)
#ifdef MATERIAL_IRIDESCENCE
    SplitSumWeights w = iridescentSplitSumWeights(m, NdotV, lut);
#else
    SplitSumWeights w = splitSumWeights(m.f0, m.f90, lut);
#endif
    vec3 irradiance = iblIrradiance(N);
#ifdef MATERIAL_ANISOTROPY
    vec3 R = anisotropicReflection(m, N, V); // the bent reflection vector
#else
    vec3 R = reflect(-V, N);
#endif
#ifdef SAMPLED_SPECULAR_IBL
    // The taps' frame, its tangent toward V: the isotropic lobe's and the sheen's.
    vec3 viewT, viewB;
    sampledSpecularViewFrame(N, V, viewT, viewB);
#endif
#if defined(SAMPLED_SPECULAR_IBL) && !defined(MATERIAL_IRIDESCENCE)
    // The lobe by its own samples; the multiple scattering scales it as the reference does, in its
    // shape (the split sum's irradiance-shaped term was 10 % off on a rough metal: docs/ibl.md).
#ifdef MATERIAL_ANISOTROPY
    vec2 lobeAlphas = anisotropicAlphas(m.alphaRoughness, m.anisotropyStrength);
    SampledSpecular lobe = sampledSpecularIbl(N, m.anisotropicT, m.anisotropicB, V, NdotV, m.perceptualRoughness,
                                              lobeAlphas.x, lobeAlphas.y, m.f0, m.f90);
    vec3 compensation = directEnergyCompensation(m.f0, vec2(lobe.albedo, 0.0));
#else
    SampledSpecular lobe = sampledSpecularIbl(N, viewT, viewB, V, NdotV, m.perceptualRoughness, m.alphaRoughness,
                                              m.alphaRoughness, m.f0, m.f90);
    vec3 compensation = directEnergyCompensation(m.f0, lut);
#endif
    vec3 specular = lobe.radiance * compensation;
#else
    R = specularDominantDirection(N, R, NdotV, m.perceptualRoughness, m.f0, m.f90);
    vec3 specular = iblPrefiltered(R, m.perceptualRoughness) * w.specular + irradiance * w.multiScatter;
#endif
    vec3 diffuse = irradiance * m.diffuseColor;
#ifdef MATERIAL_TRANSMISSION
    // Refraction through the environment (single interface, thin-walled): the transmitted lobe
    // replaces the share of the diffuse lobe given by the transmission amount, tinted by base colour.
#ifdef MATERIAL_VOLUME
    // Through a thickness (KHR_materials_volume): toward the refracted ray's exit point, absorbed on the way.
    VolumeLookup volume = volumeTransmissionLookup(vWorldPosition, N, V, uCameraPosition.xyz, m.ior, m.thickness,
                                                   uVolume.rgb);
    diffuse = mix(diffuse, iblPrefiltered(volume.direction, transmissionRoughness(m.perceptualRoughness, m.ior)) *
                               m.baseColor * volume.transmittance, m.transmission);
#else
    vec3 T = refract(-V, N, 1.0 / m.ior);
    if (dot(T, T) > 0.0)
        diffuse = mix(diffuse, iblPrefiltered(T, m.perceptualRoughness) * m.baseColor, m.transmission);
#endif
#endif
    diffuse *= w.dielectric;
#if defined(HAS_ORM_MAP) || defined(HAS_OCCLUSION_MAP)
    float specularAo = mix(1.0, specularOcclusionFromAo(NdotV, m.ao, m.alphaRoughness), m.specularOcclusion);
    color += diffuse * m.ao + specular * specularAo;
#else
    // No AO source leaves ao = 1 (material_info.glsl), where the specular occlusion is exactly 1
    // (pow(NdotV + 1, e) >= 1 clamps to 1): its pow would cost every pixel for nothing.
    color += diffuse + specular;
#endif
#ifdef MATERIAL_SHEEN
#ifdef SAMPLED_SPECULAR_IBL
    // A smooth sheen's lobe lies at grazing half vectors, where cosine-distributed taps are few: there
    // the dominant direction's estimate stays (docs/lobe-sheen.md measures both). Each estimate only
    // where it has weight.
    float sheenSampled = smoothstep(0.2, 0.4, layers.sheenRoughness);
    vec3 sheenEnvironment = sheenSampled < 1.0 ? sheenIbl(layers, N, V) : vec3(0.0);
    if (sheenSampled > 0.0)
        sheenEnvironment = mix(sheenEnvironment, sampledSheenIbl(N, viewT, viewB, V, layers.sheenRoughness) *
                                                     layers.sheenColor * layers.sheenNormalisation, sheenSampled);
#else
    vec3 sheenEnvironment = sheenIbl(layers, N, V);
#endif
    sheenLight += sheenEnvironment * m.ao;
#endif
#ifdef MATERIAL_CLEARCOAT
    coatLight += clearcoatIbl(layers, V) * m.ao;
#endif
#endif

#ifdef USE_SHADOW_CATCHER
    vec3 catcherUnshadowed = color; // the environment terms before any object occludes them
#endif
#if defined(USE_CONTACT_OCCLUSION) && !defined(REFERENCE_IBL)
    // Only the environment terms are in `color` and the lobes' light here: the sphere hides part of
    // the sky (issue 22) for every lobe alike.
    float skyVisibility = 1.0 - sphereOcclusion(vWorldPosition, normalize(vNormal), uOccluderSphere.xyz, uOccluderSphere.w);
    color *= skyVisibility;
#if defined(MATERIAL_CLEARCOAT) || defined(MATERIAL_SHEEN)
    sheenLight *= skyVisibility;
    coatLight *= skyVisibility;
#endif
#endif
#if defined(USE_MODEL_OCCLUSION) && !defined(REFERENCE_IBL)
    color *= 1.0 - sampleGroundOcclusion(vWorldPosition); // the model hides part of the ground's sky
#endif
#if defined(USE_SUN_LIGHT) && !defined(REFERENCE_IBL)
    // The sun the bake split off the environment (the reference sees it in the environment itself).
    float sunVisibility = 1.0;
#ifdef USE_SUN_SHADOWS
    sunVisibility = sunShadow(vWorldPosition, sunShadowGeometricNormal(vWorldPosition, N));
#endif
    vec3 sunLight = sunLightBrdfCosine(m, N, V, NdotV, directEnergyCompensation(m.f0, lut));
    color += sunLight * sunVisibility;
#ifdef MATERIAL_SHEEN
    sheenLight += sunSheenBrdfCosine(layers, N, V) * sunVisibility; // the layered lobes see the sun too
#endif
#ifdef MATERIAL_CLEARCOAT
    coatLight += sunClearcoatBrdfCosine(layers, V) * sunVisibility;
#endif
#ifdef USE_SHADOW_CATCHER
    catcherUnshadowed += sunLight; // the sun's shadow is one the catcher shows
#endif
#endif
#ifdef USE_PUNCTUAL_LIGHT
    vec3 L;
    vec3 radiance = pointLightRadiance(vWorldPosition, L);
    float shadow = 1.0;
#ifdef PARALLAX_SHADOWS
    vec3 lightTs = vec3(dot(L, tbn[0]), dot(L, tbn[1]), dot(L, tbn[2]));
    shadow = parallaxShadow(uv, hitDepth, lightTs, uvDx, uvDy);
#endif
#ifdef REFERENCE_IBL
    // The reference traces the light's segment against the scene (reference/scene_rays.glsl).
    vec3 lightRayOrigin = sceneRayOrigin(vWorldPosition, N);
    shadow *= sceneLightVisibility(lightRayOrigin, uLightPosition.xyz);
#endif
#if defined(USE_POINT_SHADOWS) && !defined(REFERENCE_IBL)
    shadow *= pointShadow(vWorldPosition, shadowGeometricNormal(vWorldPosition, N), L);
#endif
    PunctualSurface surface = punctualSurface(m, N, V, directEnergyCompensation(m.f0, lut));
#ifdef MATERIAL_ANISOTROPY
    vec3 lightBrdfCosine = anisotropicPunctualBrdfCosine(m, surface, L);
#else
    vec3 lightBrdfCosine = punctualBrdfCosine(m, surface, L);
#endif
    color += lightBrdfCosine * radiance * shadow;
#ifdef USE_SHADOW_CATCHER
    catcherUnshadowed += lightBrdfCosine * radiance; // the light without any shadow
#endif
#ifdef MATERIAL_SHEEN
    sheenLight += sheenPunctual(layers, N, V, L) * radiance * shadow;
#endif
#ifdef MATERIAL_CLEARCOAT
    coatLight += clearcoatPunctual(layers, V, L) * radiance * shadow;
#endif
    // Extra lights cast no parallax shadows (the benchmark grid's lights; the editor has one light).
    // Their number is a permutation (EXTRA_POINT_LIGHTS, set by the scene renderer): a run-time loop
    // count cost llvmpipe one masked-off light per pixel even with no extra light.
#if EXTRA_POINT_LIGHTS > 0
    for (int i = 0; i < EXTRA_POINT_LIGHTS; ++i) {
        radiance = extraPointLightRadiance(i, vWorldPosition, L);
#ifdef REFERENCE_IBL
        radiance *= sceneLightVisibility(lightRayOrigin, uExtraLightPosition[i].xyz);
#endif
#ifdef MATERIAL_ANISOTROPY
        lightBrdfCosine = anisotropicPunctualBrdfCosine(m, surface, L);
#else
        lightBrdfCosine = punctualBrdfCosine(m, surface, L);
#endif
        color += lightBrdfCosine * radiance;
#ifdef USE_SHADOW_CATCHER
        catcherUnshadowed += lightBrdfCosine * radiance;
#endif
#ifdef MATERIAL_SHEEN
        sheenLight += sheenPunctual(layers, N, V, L) * radiance;
#endif
#ifdef MATERIAL_CLEARCOAT
        coatLight += clearcoatPunctual(layers, V, L) * radiance;
#endif
    }
#endif
#endif

#ifdef USE_SHADOW_CATCHER
    // Only the shadow: premultiplied black at its opacity, blended over the background.
    outColor = vec4(0.0, 0.0, 0.0, shadowCatcherOpacity(color, catcherUnshadowed));
    return;
#endif
#if defined(MATERIAL_CLEARCOAT) || defined(MATERIAL_SHEEN)
    color = composeLayers(layers, color, sheenLight, coatLight);
    color += m.emissive * (1.0 - layers.clearcoat * layers.coatAlbedo); // the coat dims emission too
#else
    color += m.emissive;
#endif
#ifdef ALPHA_BLEND
    outColor = vec4(color * m.opacity, m.opacity); // premultiplied: blended with ONE, ONE_MINUS_SRC_ALPHA
#elif defined(REFERENCE_IBL)
    // Alpha 2 marks object coverage (the sky and the clear write 1): after the MSAA resolve, alpha - 1
    // is the pixel's object fraction, which the reference's RMS difference is weighted by.
    outColor = vec4(color, 2.0);
#else
    outColor = sceneOutput(color);
#endif
}
