#include "render/shadow_casters.h"

#include "scene/transform.h"

#include <algorithm>
#include <cmath>

namespace lookbench::render {

CasterBounds shadowCasterBounds(const DrawList& list, const DrawSources& sources)
{
    glm::vec3 lo(0.0f), hi(0.0f);
    CasterBounds b;
    for (const DrawItem& item : list.opaque) {
        if (!castsShadow(item))
            continue;
        const MeshBounds& mesh = item.mesh == DrawMesh::Sphere ? sources.sphere : sources.primitives[size_t(item.primitive)];
        const glm::mat4& m = item.object.model;
        const glm::vec3 c(m * glm::vec4(mesh.sphereCentre, 1.0f));
        const float scale = std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
        const glm::vec3 r(mesh.sphereRadius * scale);
        lo = b.any ? glm::min(lo, c - r) : c - r;
        hi = b.any ? glm::max(hi, c + r) : c + r;
        b.any = true;
    }
    if (b.any) {
        b.centre = 0.5f * (lo + hi);
        b.radius = 0.5f * glm::length(hi - lo);
    }
    return b;
}

glm::vec4 contactOccluderSphere(const Transform& sphereTransform)
{
    const glm::mat4 m = toMatrix(sphereTransform);
    const float radius = std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
    return glm::vec4(glm::vec3(m[3]), radius); // the unit sphere mesh is centred on its origin
}

} // namespace lookbench::render
