// The point light's shadow map (UBO binding 5), std140; C++ mirror: ShadowUniforms in
// renderer/render/shadow_frustum.h.
layout(std140, binding = 5) uniform PointShadow {
    mat4 uShadowViewProjection;
    vec4 uShadowFrustum; // x near, y far, z light radius (world), w 1 when the map is valid
    vec4 uShadowMap;     // x 1 / map size, y tan(half fov), z normal offset in texels
};
