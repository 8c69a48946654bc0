#include "scene/framing.h"

#include "scene/camera.h"
#include "scene/transform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lookbench {
namespace {

std::array<glm::vec3, 8> corners(const Box& b)
{
    std::array<glm::vec3, 8> out;
    for (int i = 0; i < 8; ++i)
        out[size_t(i)] = {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
    return out;
}

Box transformed(const glm::mat4& m, const Box& local)
{
    Box out{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
    for (const glm::vec3& p : corners(local)) {
        const glm::vec3 w = glm::vec3(m * glm::vec4(p, 1.0f));
        out.min = glm::min(out.min, w);
        out.max = glm::max(out.max, w);
    }
    return out;
}

void grow(std::optional<Box>& into, const Box& b)
{
    if (!into)
        into = b;
    else
        into = Box{glm::min(into->min, b.min), glm::max(into->max, b.max)};
}

// The near plane stays well in front of the subject: the ground plane reaches toward the eye
// beyond the subject's bounds and must not be clipped.
void fitPlanes(Camera& c, float radius)
{
    c.nearPlane = c.distance * 0.02f;
    c.farPlane = std::max(c.distance + radius * 50.0f, c.nearPlane * 1000.0f);
}
} // namespace

std::optional<glm::vec4> projectedBox(const Camera& c, const Box& box, float aspect)
{
    const glm::mat4 viewProjection = projectionMatrix(c, aspect) * viewMatrix(c);
    glm::vec4 r(std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                -std::numeric_limits<float>::max(), -std::numeric_limits<float>::max());
    for (const glm::vec3& p : corners(box)) {
        const glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
        if (!(clip.w > 1e-6f))
            return std::nullopt;
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        r = {std::min(r.x, ndc.x), std::min(r.y, ndc.y), std::max(r.z, ndc.x), std::max(r.w, ndc.y)};
    }
    return r;
}

float projectedFill(const Camera& c, const Box& box, float aspect)
{
    const std::optional<glm::vec4> r = projectedBox(c, box, aspect);
    if (!r)
        return std::numeric_limits<float>::infinity();
    return 0.5f * std::max(r->z - r->x, r->w - r->y); // NDC spans 2 per axis
}

void frameToFill(Camera& c, const Box& box, float aspect, float fill)
{
    fill = std::clamp(fill, 0.05f, 0.95f);
    const float radius = std::max(0.5f * glm::length(box.max - box.min), 1e-4f);
    c.target = 0.5f * (box.min + box.max);
    // Never inside the bounding sphere, so never inside the subject.
    const float closest = radius * 1.05f;
    const float halfY = std::tan(glm::radians(c.fovYDegrees) * 0.5f);
    const float halfX = halfY * std::max(aspect, 1e-4f);
    // Fit the distance, then re-centre; a close view of a deep box needs a few rounds to settle.
    for (int pass = 0; pass < 24; ++pass) {
        // The projected size shrinks as the eye backs away: bisect on the distance.
        float lo = closest, hi = closest;
        Camera probe = c;
        probe.distance = hi;
        fitPlanes(probe, radius);
        while (projectedFill(probe, box, aspect) > fill && hi < radius * 1e5f) {
            lo = hi;
            hi *= 2.0f;
            probe.distance = hi;
        }
        if (hi > closest) {
            for (int i = 0; i < 40; ++i) {
                probe.distance = 0.5f * (lo + hi);
                (projectedFill(probe, box, aspect) > fill ? lo : hi) = probe.distance;
            }
        }
        c.distance = hi;
        fitPlanes(c, radius);
        // Perspective makes the near corners loom: move the target so the projection is centred.
        const std::optional<glm::vec4> r = projectedBox(c, box, aspect);
        if (!r)
            break;
        const glm::vec2 offset(0.5f * (r->x + r->z), 0.5f * (r->y + r->w));
        if (std::abs(offset.x) < 1e-4f && std::abs(offset.y) < 1e-4f)
            break;
        const glm::mat4 view = viewMatrix(c);
        const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
        const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
        // A shift moves a point at depth z by shift / z in NDC: scaling by the nearest corner's depth
        // never overshoots (the extremes are at least that deep) and converges over the rounds.
        float nearest = c.distance;
        for (const glm::vec3& p : corners(box))
            nearest = std::min(nearest, -(view * glm::vec4(p, 1.0f)).z);
        nearest = std::max(nearest, 1e-3f * c.distance);
        c.target += (offset.x * halfX * nearest) * right + (offset.y * halfY * nearest) * up;
    }
    // The eye must stay out of the sphere about the box centre even after the target moved.
    const glm::vec3 centre = 0.5f * (box.min + box.max);
    const glm::vec3 eye = cameraPosition(c);
    if (glm::length(eye - centre) < closest) {
        c.target = centre;
        c.distance = std::max(c.distance, closest);
    }
    fitPlanes(c, radius + glm::length(c.target - centre));
}

std::optional<Box> subjectBounds(const SceneObjects& objects, const std::optional<Box>& modelWorld)
{
    std::optional<Box> out;
    if (objects.showSphere)
        grow(out, sphereBox(objects.sphereTransform));
    if (objects.showModel && modelWorld)
        grow(out, *modelWorld);
    if (!out && objects.showPlane)
        out = transformed(toMatrix(objects.planeTransform), Box{{-0.5f, 0.0f, -0.5f}, {0.5f, 0.0f, 0.5f}}); // the 1 x 1 mesh
    return out;
}

Transform groundUnder(const Box& box, const std::optional<Box>& alsoHold)
{
    const glm::vec3 centre = 0.5f * (box.min + box.max);
    const glm::vec3 half = 0.5f * (box.max - box.min);
    float extent = kGroundFootprints * std::max({half.x, half.z, 0.25f * half.y, 1e-3f});
    if (alsoHold)
        for (const glm::vec3& p : corners(*alsoHold))
            extent = std::max(extent, 2.2f * std::max(std::abs(p.x - centre.x), std::abs(p.z - centre.z))); // scale = side
    Transform t;
    t.position = {centre.x, box.min.y, centre.z};
    t.scale = {extent, 1.0f, extent};
    return t;
}

Transform sphereBeside(const Box& box)
{
    const glm::vec3 size = box.max - box.min;
    const float radius = std::max(0.25f * std::max({size.x, size.y, size.z}), 1e-3f);
    Transform t;
    t.position = {box.max.x + 1.5f * radius, box.min.y + radius, 0.5f * (box.min.z + box.max.z)};
    t.scale = glm::vec3(radius);
    return t;
}

Box sphereBox(const Transform& t)
{
    return transformed(toMatrix(t), Box{glm::vec3(-1.0f), glm::vec3(1.0f)});
}

Camera defaultEditorCamera(float fovYDegrees, float aspect)
{
    Camera c;
    c.fovYDegrees = fovYDegrees;
    frameToFill(c, sphereBox(SceneObjects{}.sphereTransform), aspect, kDefaultViewFill);
    return c;
}

} // namespace lookbench
