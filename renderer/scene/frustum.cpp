#include "scene/frustum.h"

#include <cmath>

namespace lookbench {

bool boxOutsideFrustum(const glm::mat4& clipFromLocal, const glm::vec3& boxMin, const glm::vec3& boxMax)
{
    // Bit i set: every corner so far is outside plane i (x < -w, x > w, y < -w, y > w, z < -w, z > w).
    unsigned outsideAll = 0x3Fu;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner((c & 1) ? boxMax.x : boxMin.x, (c & 2) ? boxMax.y : boxMin.y,
                               (c & 4) ? boxMax.z : boxMin.z);
        const glm::vec4 p = clipFromLocal * glm::vec4(corner, 1.0f);
        // A NaN corner (broken transform or bounds) is treated as inside: never cull on bad data.
        if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w)))
            return false;
        unsigned outside = 0;
        outside |= p.x < -p.w ? 1u : 0u;
        outside |= p.x > p.w ? 2u : 0u;
        outside |= p.y < -p.w ? 4u : 0u;
        outside |= p.y > p.w ? 8u : 0u;
        outside |= p.z < -p.w ? 16u : 0u;
        outside |= p.z > p.w ? 32u : 0u;
        outsideAll &= outside;
        if (outsideAll == 0)
            return false;
    }
    return true;
}

bool sphereOutsideFrustum(const glm::mat4& clipFromLocal, const glm::vec3& centre, float radius)
{
    const glm::mat4 m = glm::transpose(clipFromLocal); // m[i] is row i of clipFromLocal
    const glm::vec4 planes[6] = {m[3] + m[0], m[3] - m[0], m[3] + m[1], m[3] - m[1], m[3] + m[2], m[3] - m[2]};
    for (const glm::vec4& p : planes) {
        // Signed distance times |n|; the plane keeps the frustum on its positive side.
        const float distance = glm::dot(glm::vec3(p), centre) + p.w;
        const float reach = radius * glm::length(glm::vec3(p));
        if (!std::isfinite(distance) || !std::isfinite(reach))
            return false;
        if (distance < -reach)
            return true;
    }
    return false;
}

} // namespace lookbench
