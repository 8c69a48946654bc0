// Skybox: the cube is drawn around the eye with the view's rotation only and z = w, so it lands on
// the far plane (depth 1) whatever the near and far planes are.
//
// SKY_FACES (the environment's own sky): the environment's faces themselves, turned into the
// world by the environment's rotation, each reading its layer of the bordered face texture
// (scene/sky_faces.comp.glsl). The face coordinates are affine on a face's plane, so their
// perspective-correct interpolation is exact, as the cube's direction is.
#include "scene/frame_uniforms.glsl"

#ifdef SKY_FACES
#include "common/cube_map.glsl"
layout(binding = 8) uniform sampler2DArray uSkyFaces; // only its size is read here
out vec2 vFaceCoord; // texture coordinate in the bordered layer
// Per face, not per pixel: on llvmpipe a flat input costs a fragment less than a uniform read
// (measured: docs/performance.md).
flat out float vLayer;
flat out float vScale; // uSky.x

// The inverse of environmentDirection(): the environment's frame back into the world's.
vec3 worldDirection(vec3 e)
{
    float c = uEnvRotation[0][0], s = uEnvRotation[2][0];
    return vec3(c * e.x - s * e.z, e.y, c * e.z + s * e.x);
}

void main()
{
    // Six faces of two triangles, no vertex data: vertex i is corner i % 6 of face i / 6.
    const vec2 corners[6] = vec2[6](vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(1.0, 1.0), vec2(0.0, 0.0),
                                    vec2(1.0, 1.0), vec2(0.0, 1.0));
    int face = gl_VertexID / 6;
    vec2 st = corners[gl_VertexID % 6];
    float size = float(textureSize(uSkyFaces, 0).x - 2);
    vFaceCoord = (1.0 + st * size) / (size + 2.0);
    vLayer = float(face);
    vScale = uSky.x;
    vec4 clip = uSkyViewProjection * vec4(worldDirection(cubeFaceDirection(face, st)), 1.0);
    gl_Position = clip.xyww;
}
#else
layout(location = 0) in vec3 aPosition;
out vec3 vDirection; // in the environment's frame (scene/sky_radiance.glsl)

void main()
{
    vDirection = environmentDirection(aPosition);
    vec4 clip = uSkyViewProjection * vec4(aPosition, 1.0);
    gl_Position = clip.xyww;
}
#endif
