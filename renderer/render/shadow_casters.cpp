#include "render/shadow_casters.h"

#include "scene/transform.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lookbench::render {

CasterBounds shadowCasterBounds(const DrawList& list, const DrawSources& sources)
{
    // Each caster's world bounding sphere; the result is centred on their extents' box and reaches
    // the farthest of them (exact for one sphere, never looser than the box's half diagonal).
    std::vector<glm::vec4> spheres;
    glm::vec3 lo(0.0f), hi(0.0f);
    for (const DrawItem& item : list.shadowCasters) {
        const MeshBounds& mesh = item.mesh == DrawMesh::Sphere ? sources.sphere : sources.primitives[size_t(item.primitive)];
        const glm::mat4& m = item.object.model;
        const glm::vec3 c(m * glm::vec4(mesh.sphereCentre, 1.0f));
        const float scale = std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
        const float r = mesh.sphereRadius * scale;
        lo = spheres.empty() ? c - glm::vec3(r) : glm::min(lo, c - glm::vec3(r));
        hi = spheres.empty() ? c + glm::vec3(r) : glm::max(hi, c + glm::vec3(r));
        spheres.emplace_back(c, r);
    }
    CasterBounds b;
    if (spheres.empty())
        return b;
    b.any = true;
    b.centre = 0.5f * (lo + hi);
    for (const glm::vec4& s : spheres)
        b.radius = std::max(b.radius, glm::length(glm::vec3(s) - b.centre) + s.w);
    return b;
}

glm::vec4 contactOccluderSphere(const Transform& sphereTransform)
{
    const glm::mat4 m = toMatrix(sphereTransform);
    const float radius = std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
    return glm::vec4(glm::vec3(m[3]), radius); // the unit sphere mesh is centred on its origin
}

} // namespace lookbench::render
