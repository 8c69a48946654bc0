// The reference mode's estimate of the layered lobes' environment light (docs/lobe-*.md): the coat's
// GGX lobe around its own normal and the sheen's Charlie lobe, each integrated over the environment
// cube's base level by Monte Carlo, so the difference view measures the real-time approximations
// (split sum at the coat roughness; irradiance times sheen albedo) and nothing else: both paths
// stack the lobes with the same composeLayers() (pbr/layers.glsl). Two techniques per lobe, combined
// by the power heuristic as the base's estimator does: the lobe's own sampling (GGX visible normals
// for the coat, cosine for the sheen) and the environment's luminance.
// Every direction is traced against the scene as the base's are (occlusion only, no interreflection).
// C++ twins: clearcoatBrdfCosine() and sheenBrdfCosine() in renderer/math/layered_brdf.h.
#include "reference/environment_estimator.glsl"
#include "pbr/layers.glsl"

// Density of L = reflect(-V, h) with h from GGX's visible normals around n (0 below n's horizon).
float visibleNormalPdf(vec3 n, vec3 V, vec3 L, float NdotV, float alpha, float g1)
{
    float NdotH = clamp(dot(n, normalize(L + V)), 0.0, 1.0);
    return dot(n, L) > 0.0 ? g1 * distributionGgx(NdotH, alpha) / (4.0 * NdotV) : 0.0;
}

void referenceLayerLighting(MaterialInfo m, LayerInfo l, vec3 worldPosition, vec3 N, vec3 V, inout vec3 sheenLight,
                            inout vec3 coatLight)
{
    vec3 origin = sceneRayOrigin(worldPosition, N);
    uint count = max(uReference.y, 1u);
    // Rotations of their own, so the lobes' samples are not in lockstep with the base's.
    vec2 rotation = cranleyPattersonRotation(uvec2(gl_FragCoord.xy), uReference.x ^ 0x27d4eb2fu);
    vec2 lightRotation = cranleyPattersonRotation(uvec2(gl_FragCoord.xy), uReference.x ^ 0x165667b1u);
    vec3 coat = vec3(0.0), sheen = vec3(0.0);
#ifdef MATERIAL_CLEARCOAT
    vec3 tc, bc;
    orthonormalBasis(l.Nc, tc, bc);
    vec3 vc = vec3(dot(V, tc), dot(V, bc), l.NcdotV);
    float coatAlpha = l.clearcoatRoughness * l.clearcoatRoughness;
    float coatG1 = smithG1Ggx(l.NcdotV, coatAlpha);
    float coatK = smithKIbl(l.clearcoatRoughness);
#endif
#ifdef MATERIAL_SHEEN
    vec3 ts, bs;
    orthonormalBasis(N, ts, bs);
#endif
    for (uint i = 0u; i < count; ++i) {
        vec2 point = hammersley(i, count);
        vec2 xi = fract(point + rotation);
        vec3 Le = sampleEnvironmentDirection(fract(point + lightRotation));
        float envPdf = environmentPdf(Le);
        vec3 envRadiance = sceneOccluded(origin, Le, 1e30) ? vec3(0.0) : referenceEnvironmentRadiance(Le);
#ifdef MATERIAL_CLEARCOAT
        vec3 h = sampleGgxVisibleNormal(vc, coatAlpha, xi);
        vec3 Lc = reflect(-V, h.x * tc + h.y * bc + h.z * l.Nc);
        float pc = visibleNormalPdf(l.Nc, V, Lc, l.NcdotV, coatAlpha, coatG1);
        float pce = environmentPdf(Lc);
        if (pc > 0.0 && !sceneOccluded(origin, Lc, 1e30))
            coat += clearcoatBrdfCosine(l.clearcoatRoughness, coatK, l.Nc, V, Lc) * referenceEnvironmentRadiance(Lc) *
                    (pc / (pc * pc + pce * pce));
        float pec = visibleNormalPdf(l.Nc, V, Le, l.NcdotV, coatAlpha, coatG1);
        coat += clearcoatBrdfCosine(l.clearcoatRoughness, coatK, l.Nc, V, Le) * envRadiance *
                (envPdf / (pec * pec + envPdf * envPdf));
#endif
#ifdef MATERIAL_SHEEN
        vec3 s = cosineSampleHemisphere(xi);
        vec3 Ls = s.x * ts + s.y * bs + s.z * N;
        float ps = max(dot(N, Ls), 0.0) * INV_PI;
        float pse = environmentPdf(Ls);
        if (ps > 0.0 && !sceneOccluded(origin, Ls, 1e30))
            sheen += sheenBrdfCosine(l.sheenRoughness, N, V, Ls) * referenceEnvironmentRadiance(Ls) *
                     (ps / (ps * ps + pse * pse));
        float pes = max(dot(N, Le), 0.0) * INV_PI;
        sheen += sheenBrdfCosine(l.sheenRoughness, N, V, Le) * envRadiance * (envPdf / (pes * pes + envPdf * envPdf));
#endif
    }
    coatLight += coat * (m.ao / float(count));
    sheenLight += l.sheenColor * sheen * (l.sheenNormalisation * m.ao / float(count));
}
