// The HDRI's sun as a directional light of angular size (issue 22, UBO binding 8), std140; C++ mirror:
// SunUniforms in renderer/render/sun_light_pass.h.
layout(std140, binding = 8) uniform SunLight {
    vec4 uSunDirection;   // xyz world, toward the sun; w cos(angular radius)
    vec4 uSunIrradiance;  // rgb irradiance times the environment's scale; w sin(angular radius)
    mat4 uSunShadowViewProjection; // world -> the sun shadow map's clip space (orthographic, along -L)
    vec4 uSunShadow;      // x 1 / map size, y map uv per world unit, z tan(angular radius), w 1 when valid
    vec4 uSunShadowDepth; // x world units of the map's depth range [0, 1], y normal offset (world), z angular radius
};
