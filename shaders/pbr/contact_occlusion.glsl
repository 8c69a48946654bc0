// Contact lighting (issue 22, USE_CONTACT_OCCLUSION): the preview sphere hides the cosine-weighted
// fraction cos(theta) (R / d)^2 of a receiver's sky (exact while the sphere is wholly above the
// receiver's horizon, as for every ground point); the environment terms are scaled by what is left.
// C++ twin: math::sphereOcclusion() in renderer/math/sphere_occlusion.h.
layout(std140, binding = 6) uniform ContactOcclusion {
    vec4 uOccluderSphere; // xyz world centre, w radius (0: none)
};

float sphereOcclusion(vec3 position, vec3 normal, vec3 centre, float radius)
{
    vec3 toCentre = centre - position;
    float d2 = dot(toCentre, toCentre);
    if (d2 <= radius * radius)
        return 0.0; // on (or in) the sphere: it does not occlude its own surface
    float cosTheta = max(dot(normal, toCentre) * inversesqrt(d2), 0.0);
    return min(cosTheta * radius * radius / d2, 1.0);
}
