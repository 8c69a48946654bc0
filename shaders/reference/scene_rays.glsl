// Rays against the scene for the reference mode (issue 22): the preview sphere and the ground plane
// as exact shapes under their transforms, and a BVH over the model's triangles in model space, which
// rays enter through uModelFromWorld (t stays the world distance: the transform is affine), so that a
// move of the model uploads a matrix, not a BVH.
// C++ twin: RayScene::occluded in renderer/render/ray_scene.h (same rules) over TriangleBvh
// (renderer/geometry/bvh.h: same node layout, slab test and triangle test). Occlusion only: a
// blocked direction brings no light; light reflected between objects is not followed.
layout(std140, binding = 4) uniform ReferenceScene {
    mat4 uSphereFromWorld;
    mat4 uPlaneFromWorld;
    uvec4 uSceneShapes; // x: sphere shown, y: plane shown, z: BVH node count (0: no triangles)
    vec4 uSceneRay;     // x: origin offset along the geometric normal, y: tMin
    mat4 uModelFromWorld; // into the BVH's space
};
// Two vec4 per node: (min, rightOrFirst bits), (max, count bits); count 0: interior, left child next.
layout(std430, binding = 2) readonly buffer ReferenceBvhNodes {
    vec4 uBvhNodes[];
};
// Three vec4 per triangle (a, b, c), in BVH leaf order.
layout(std430, binding = 3) readonly buffer ReferenceBvhTriangles {
    vec4 uBvhTriangles[];
};

const int kBvhStackSize = 49; // TriangleBvh::kMaxDepth + 1
const float kOnSphere = 3e-3; // ray_scene.cpp

bool sphereOccludes(vec3 origin, vec3 direction, float tMax)
{
    if (uSceneShapes.x == 0u)
        return false;
    vec3 o = (uSphereFromWorld * vec4(origin, 1.0)).xyz;
    vec3 d = mat3(uSphereFromWorld) * direction;
    float a = dot(d, d), b = dot(o, d), c = dot(o, o) - 1.0;
    if (c < kOnSphere || a <= 0.0)
        return false; // the origin is on the sphere: a convex surface does not shadow itself
    float disc = b * b - a * c;
    if (disc < 0.0)
        return false;
    float t = (-b - sqrt(disc)) / a;
    return t > uSceneRay.y && t < tMax;
}

bool planeOccludes(vec3 origin, vec3 direction, float tMax)
{
    if (uSceneShapes.y == 0u)
        return false;
    vec3 o = (uPlaneFromWorld * vec4(origin, 1.0)).xyz;
    vec3 d = mat3(uPlaneFromWorld) * direction;
    if (abs(d.y) < 1e-30)
        return false;
    float t = -o.y / d.y;
    vec3 p = o + t * d;
    return t > uSceneRay.y && t < tMax && abs(p.x) <= 0.5 && abs(p.z) <= 0.5;
}

// C++ twin: safeInverse() and rayHitsBox() in renderer/geometry/bvh.h.
vec3 safeInverse(vec3 d)
{
    return mix(sign(d) * 1e30 + vec3(equal(d, vec3(0.0))) * 1e30, 1.0 / d, greaterThan(abs(d), vec3(1e-30)));
}

bool rayHitsBox(vec3 boxMin, vec3 boxMax, vec3 origin, vec3 inverseDirection, float tMin, float tMax)
{
    vec3 t0 = (boxMin - origin) * inverseDirection, t1 = (boxMax - origin) * inverseDirection;
    vec3 tNear = min(t0, t1), tFar = max(t0, t1);
    float enter = max(max(tNear.x, tNear.y), max(tNear.z, tMin));
    float leave = min(min(tFar.x, tFar.y), min(tFar.z, tMax));
    return enter <= leave;
}

// Moeller-Trumbore, both faces; C++ twin: intersectTriangle() in renderer/geometry/bvh.h.
bool intersectTriangle(int index, vec3 origin, vec3 direction, float tMin, float tMax)
{
    vec3 a = uBvhTriangles[3 * index].xyz;
    vec3 e1 = uBvhTriangles[3 * index + 1].xyz - a, e2 = uBvhTriangles[3 * index + 2].xyz - a;
    vec3 p = cross(direction, e2);
    float det = dot(e1, p);
    if (abs(det) < 1e-20)
        return false;
    float invDet = 1.0 / det;
    vec3 s = origin - a;
    float u = dot(s, p) * invDet;
    if (u < 0.0 || u > 1.0)
        return false;
    vec3 q = cross(s, e1);
    float v = dot(direction, q) * invDet;
    if (v < 0.0 || u + v > 1.0)
        return false;
    float t = dot(e2, q) * invDet;
    return t > tMin && t < tMax;
}

// C++ twin: TriangleBvh::anyHit.
bool trianglesOcclude(vec3 worldOrigin, vec3 worldDirection, float tMax)
{
    if (uSceneShapes.z == 0u)
        return false;
    vec3 origin = (uModelFromWorld * vec4(worldOrigin, 1.0)).xyz;
    vec3 direction = mat3(uModelFromWorld) * worldDirection;
    vec3 inv = safeInverse(direction);
    uint stack[kBvhStackSize];
    int top = 0;
    stack[top++] = 0u;
    while (top > 0) {
        uint node = stack[--top];
        vec4 lo = uBvhNodes[2u * node], hi = uBvhNodes[2u * node + 1u];
        if (!rayHitsBox(lo.xyz, hi.xyz, origin, inv, uSceneRay.y, tMax))
            continue;
        uint first = floatBitsToUint(lo.w), count = floatBitsToUint(hi.w);
        if (count == 0u) {
            if (top + 2 > kBvhStackSize)
                return false; // cannot happen with TriangleBvh's depth limit
            stack[top++] = first;
            stack[top++] = node + 1u;
            continue;
        }
        for (uint i = first; i < first + count; ++i)
            if (intersectTriangle(int(i), origin, direction, uSceneRay.y, tMax))
                return true;
    }
    return false;
}

bool sceneOccluded(vec3 origin, vec3 direction, float tMax)
{
    return sphereOccludes(origin, direction, tMax) || planeOccludes(origin, direction, tMax) ||
           trianglesOcclude(origin, direction, tMax);
}

// Where the rays of a shaded point start: off the surface along its geometric normal (the
// triangle's, from the position's derivatives), turned to the side of the shading normal N.
vec3 sceneRayOrigin(vec3 worldPosition, vec3 N)
{
    vec3 g = cross(dFdx(worldPosition), dFdy(worldPosition));
    float len2 = dot(g, g);
    vec3 Ng = len2 > 1e-30 ? g * inversesqrt(len2) : N;
    Ng = dot(Ng, N) < 0.0 ? -Ng : Ng;
    return worldPosition + Ng * uSceneRay.x;
}

// 1 when nothing blocks the segment from the shaded point to a point light, else 0.
float sceneLightVisibility(vec3 origin, vec3 lightPosition)
{
    vec3 toLight = lightPosition - origin;
    float distance = length(toLight);
    if (distance <= 0.0)
        return 1.0;
    return sceneOccluded(origin, toLight / distance, distance * (1.0 - 1e-4)) ? 0.0 : 1.0;
}
