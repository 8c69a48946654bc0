// Per-frame data (UBO binding 0), std140; the C++ mirror is FrameUniforms in
// renderer/render/gpu_uniforms.h. Keep the two in step.
layout(std140, binding = 0) uniform FrameUniforms {
    mat4 uView;
    mat4 uProjection;
    mat4 uViewProjection;
    mat4 uSkyViewProjection; // projection * rotation part of view: the skybox stays at infinity
    mat4 uSkyInverseViewProjection; // its inverse: NDC -> direction, for the multisample resolve's sky
    mat4 uEnvRotation;       // world direction -> environment lookup direction (inverse of the env rotation)
    vec4 uCameraPosition;    // xyz, world
    vec4 uEnvironment;       // x: 2^EV * intensity, y: prefilter max LOD (levels - 1), z: background LOD, w: background mode
    vec4 uBackgroundColor;   // rgb, linear
    vec4 uLightPosition;     // xyz, world
    vec4 uLightRadiance;     // rgb: colour * intensity (radiance at distance 1)
    vec4 uExtraLightPosition[3]; // further point lights (SceneDescription::extraLights), xyz world
    vec4 uExtraLightRadiance[3];
    vec4 uExtraLightCount;   // x: how many of the extra lights are in use
    vec4 uDisplay;           // direct display only: x exposure scale 2^EV, y white point
    vec4 uSky;               // skybox scales: x environment, y solid colour (times uDisplay.x in direct display)
    vec4 uPixelOrigin;       // xy: the frame's first pixel in the whole image (a tile's offset; 0 untiled)
};

// Per-draw data (UBO binding 1).
layout(std140, binding = 1) uniform ObjectUniforms {
    mat4 uModel;
    mat4 uNormalMatrix;      // inverse-transpose of the model's 3x3, in a mat4 for std140
    vec4 uObjectColor;       // gizmo colour (rgb)
};

// Environment rotation applied to a world direction before any cube lookup (CONVENTIONS.md). The
// environment only turns about +Y (SceneRenderer builds uEnvRotation from rotationDegrees alone), so
// the matrix is [c 0 s; 0 1 0; -s 0 c]: four products instead of a 3x3 product, on every pixel's
// two or three lookups.
vec3 environmentDirection(vec3 worldDirection)
{
    float c = uEnvRotation[0][0], s = uEnvRotation[2][0];
    return vec3(c * worldDirection.x + s * worldDirection.z, worldDirection.y,
                c * worldDirection.z - s * worldDirection.x);
}
