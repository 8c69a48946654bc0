// Contact lighting from a model (issue 22, USE_MODEL_OCCLUSION): the fraction of the ground's sky the
// model hides, baked by rays against its BVH into a map over the ground around it
// (renderer/render/ground_occlusion.h); one bilinear tap, 0 outside the map (border 0).
// C++ twin: render::sampleGroundOcclusion() in renderer/render/ground_occlusion.cpp.
layout(std140, binding = 7) uniform ModelOcclusion {
    mat4 uGroundOcclusionFromWorld; // world position -> map (u, v) in xy
};
layout(binding = 15) uniform sampler2D uGroundOcclusion;

float sampleGroundOcclusion(vec3 worldPosition)
{
    return texture(uGroundOcclusion, (uGroundOcclusionFromWorld * vec4(worldPosition, 1.0)).xy).r;
}
