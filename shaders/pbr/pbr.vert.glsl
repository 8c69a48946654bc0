// Main vertex stage of the PBR program: world position, normal and (when a map needs them) the
// vertex tangent frame, plus the material's UV transform.
#include "scene/frame_uniforms.glsl"
#include "pbr/material_uniforms.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv0;
#ifdef HAS_UV1
layout(location = 4) in vec2 aUv1;
#endif

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
#ifdef HAS_UV1
out vec2 vUv1;
#endif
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
#ifdef HAS_TEXTURE_TRANSFORMS
    vUv = aUv0; // each slot applies its own transform in the fragment stage (material_info.glsl)
#else
    vUv = aUv0 * uUvTransform.xy + uUvTransform.zw;
#endif
#ifdef HAS_UV1
    vUv1 = aUv1;
#endif
    gl_Position = uViewProjection * world;
}
