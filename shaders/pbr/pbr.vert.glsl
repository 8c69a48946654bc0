// Main vertex stage of the PBR program: world position, normal and (when a map needs them) the
// vertex tangent frame, plus the material's UV transform.
#include "scene/frame_uniforms.glsl"
#include "pbr/material_uniforms.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv0;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
#ifdef HAS_VERTEX_TANGENTS
out vec4 vTangent;
#endif

void main()
{
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vNormal = mat3(uNormalMatrix) * aNormal;
#ifdef HAS_VERTEX_TANGENTS
    // Tangents follow the surface, so they transform with the model matrix, not the normal matrix.
    vTangent = vec4(mat3(uModel) * aTangent.xyz, aTangent.w);
#endif
    vUv = aUv0 * uUvTransform.xy + uUvTransform.zw;
    gl_Position = uViewProjection * world;
}
