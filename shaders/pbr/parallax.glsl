// Parallax occlusion mapping (Tatarchuk 2006): march the view ray down through the height field in
// layers, then intersect the last segment linearly for the hit. Depth = 1 - height (CONVENTIONS.md:
// height 1 is the top); the scale is the UV distance of depth 1.
// Tangent-space directions: x along T (+u), y along B (the image's top, -v), z along N.

// Hard cap of the march so the loop is bounded whatever the material says.
const int PARALLAX_MAX_LOOP = 128;
// Below this cosine (about 3 degrees above the surface) the offset is clamped: at true grazing angles
// the ray would travel arbitrarily far across the texture.
const float PARALLAX_MIN_COS = 0.05;

vec2 tangentToUv(vec2 dirTs)
{
    return vec2(dirTs.x, -dirTs.y);
}

float parallaxDepth(vec2 uv, vec2 dx, vec2 dy)
{
    // textureGrad: the loop is non-uniform control flow, implicit derivatives are undefined there.
    return 1.0 - textureGrad(uHeightMap, uv, dx, dy).r;
}

float parallaxStepCount(float cosView)
{
    // More layers at grazing angles, where the ray crosses more texels (steps adapt to the view angle).
    float steps = mix(uParallax.z, uParallax.y, clamp(cosView, 0.0, 1.0));
    return clamp(floor(steps + 0.5), 1.0, float(PARALLAX_MAX_LOOP));
}

// Returns the displaced UV; *hitDepth gets the depth (0..1) of the hit for self-shadowing.
vec2 parallaxOcclusionUv(vec2 uv, vec3 viewTs, out float hitDepth)
{
    vec2 dx = dFdx(uv), dy = dFdy(uv);
    float cosView = max(viewTs.z, PARALLAX_MIN_COS);
    float steps = parallaxStepCount(cosView);
    float layer = 1.0 / steps;
    // The ray enters the surface away from the viewer: UV moves by -V.xy / V.z per unit depth.
    vec2 delta = -tangentToUv(viewTs.xy) / cosView * uParallax.x * layer;

    vec2 currentUv = uv;
    float currentLayer = 0.0;
    float currentDepth = parallaxDepth(currentUv, dx, dy);
    vec2 previousUv = uv;
    float previousLayer = 0.0;
    float previousDepth = currentDepth;
    for (int i = 0; i < PARALLAX_MAX_LOOP; ++i) {
        if (currentLayer >= currentDepth || float(i) >= steps)
            break;
        previousUv = currentUv;
        previousLayer = currentLayer;
        previousDepth = currentDepth;
        currentUv += delta;
        currentLayer += layer;
        currentDepth = parallaxDepth(currentUv, dx, dy);
    }
    // Refinement: the height profile between the last two samples is taken as linear and the ray is
    // intersected with it (above >= 0 before the crossing, below <= 0 after it).
    float below = currentDepth - currentLayer;
    float above = previousDepth - previousLayer;
    float denom = below - above;
    float t = abs(denom) > 1e-6 ? below / denom : 0.0;
    hitDepth = mix(currentLayer, previousLayer, t);
    return mix(currentUv, previousUv, t);
}

#ifdef PARALLAX_SHADOWS
// Soft self-shadowing (Tatarchuk 2006): march from the hit toward the light; the deepest penetration
// of the height field above the ray, weighted down with distance, darkens the light.
float parallaxShadow(vec2 uv, float hitDepth, vec3 lightTs, vec2 dx, vec2 dy)
{
    if (lightTs.z <= 0.0 || hitDepth <= 0.0)
        return 1.0;
    float cosLight = max(lightTs.z, PARALLAX_MIN_COS);
    float steps = parallaxStepCount(cosLight);
    float layer = hitDepth / steps;
    vec2 delta = tangentToUv(lightTs.xy) / cosLight * uParallax.x * layer;
    vec2 p = uv + delta;
    float rayDepth = hitDepth - layer;
    float occlusion = 0.0;
    for (int i = 1; i < PARALLAX_MAX_LOOP; ++i) {
        if (float(i) >= steps || rayDepth <= 0.0)
            break;
        float d = parallaxDepth(p, dx, dy);
        // Penetration in depth units, scaled so a full-depth occluder near the hit shadows fully.
        occlusion = max(occlusion, (rayDepth - d) * (1.0 - float(i) / steps) * 8.0);
        p += delta;
        rayDepth -= layer;
    }
    return 1.0 - clamp(occlusion, 0.0, 1.0);
}
#endif
