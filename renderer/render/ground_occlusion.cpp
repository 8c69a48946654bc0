#include "render/ground_occlusion.h"

#include "render/ray_scene.h"
#include "scene/transform.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

namespace lookbench::render {
namespace {
// Half side of the map beyond the footprint, in heights of the model's top above the plane.
constexpr float kReachInHeights = 2.5f;

std::uint32_t hash(std::uint32_t x)
{
    // lowbias32 (Wellons): a well-mixed 32-bit hash for the per-texel shift of the strata.
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float unitFloat(std::uint32_t bits)
{
    return float(bits >> 8) * (1.0f / 16777216.0f);
}

// The plane's frame in world units: origin, unit axes along its local x and z, unit normal.
struct PlaneFrame {
    glm::vec3 origin, ex, ez, n;
};

PlaneFrame planeFrame(const Transform& plane)
{
    const glm::mat4 m = toMatrix(plane);
    PlaneFrame f;
    f.origin = glm::vec3(m * glm::vec4(0, 0, 0, 1));
    f.ex = glm::normalize(glm::vec3(m[0]));
    f.ez = glm::normalize(glm::vec3(m[2]));
    f.n = glm::normalize(glm::mat3(glm::transpose(glm::inverse(m))) * glm::vec3(0, 1, 0));
    // An orthonormal frame even under shear: ez re-made perpendicular to n and ex.
    f.ex = glm::normalize(f.ex - f.n * glm::dot(f.ex, f.n));
    f.ez = glm::cross(f.ex, f.n);
    if (glm::dot(f.ez, glm::normalize(glm::vec3(m[2]))) < 0.0f)
        f.ez = -f.ez;
    return f;
}
} // namespace

GroundOcclusionBaker::GroundOcclusionBaker() = default;
GroundOcclusionBaker::~GroundOcclusionBaker() = default;

void GroundOcclusionBaker::forgetModel()
{
    m_rays.reset();
    m_model = nullptr;
}

GroundOcclusionMap bakeGroundOcclusion(const GroundOcclusionInputs& inputs)
{
    return GroundOcclusionBaker().bake(inputs);
}

GroundOcclusionMap GroundOcclusionBaker::bake(const GroundOcclusionInputs& in, const GroundOcclusionBakeControl& control)
{
    GroundOcclusionMap map;
    if (!in.model || in.settings.size < 2 || in.settings.raysPerTexel < 1)
        return map;
    if (m_model != in.model || !m_rays) {
        // The model alone, as the reference traces it, in model space.
        SceneDescription scene;
        scene.objects.showSphere = false;
        scene.objects.showPlane = false;
        scene.objects.showModel = true;
        std::shared_ptr<const ModelRays> modelRays = buildModelRays(*in.model, control.cancelModel);
        if (!modelRays)
            return map; // cancelled while building the BVH
        m_rays = std::make_unique<RayScene>(scene, std::move(modelRays));
        m_model = in.model;
    }
    const RayScene& rays = *m_rays;
    if (rays.bvh().empty())
        return map;
    const glm::mat4 modelToWorld = toMatrix(in.modelTransform);
    const float det = glm::determinant(glm::mat3(modelToWorld));
    if (!std::isfinite(det) || std::abs(det) < 1e-30f)
        return map;
    const glm::mat4 worldToModel = glm::inverse(modelToWorld);

    const PlaneFrame f = planeFrame(in.planeTransform);
    if (!std::isfinite(glm::dot(f.origin + f.ex + f.ez + f.n, glm::vec3(1.0f))))
        return map; // a plane of zero scale has no frame
    // The model's extent in the plane's frame (its triangles' vertices: exact, any transform).
    glm::vec2 lo(1e30f), hi(-1e30f);
    float top = -1e30f;
    for (const BvhTriangle& t : rays.bvh().triangles())
        for (const glm::vec3& local : {t.a, t.b, t.c}) {
            const glm::vec3 d = glm::vec3(modelToWorld * glm::vec4(local, 1.0f)) - f.origin;
            const glm::vec2 q(glm::dot(d, f.ex), glm::dot(d, f.ez));
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
            top = std::max(top, glm::dot(d, f.n));
        }
    if (!(top > 0.0f) || !std::isfinite(top) || !std::isfinite(lo.x + lo.y + hi.x + hi.y))
        return map; // nothing above the plane's front side
    const glm::vec2 centre = 0.5f * (lo + hi);
    const float half = 0.5f * std::max(hi.x - lo.x, hi.y - lo.y) + kReachInHeights * top;
    const float side = 2.0f * half;
    // uv = ((p - origin) . ex - (centre.x - half)) / side, likewise along ez.
    glm::mat4 uv(0.0f);
    uv[0] = glm::vec4(f.ex.x / side, f.ez.x / side, f.n.x, 0.0f);
    uv[1] = glm::vec4(f.ex.y / side, f.ez.y / side, f.n.y, 0.0f);
    uv[2] = glm::vec4(f.ex.z / side, f.ez.z / side, f.n.z, 0.0f);
    uv[3] = glm::vec4((-glm::dot(f.origin, f.ex) - (centre.x - half)) / side,
                      (-glm::dot(f.origin, f.ez) - (centre.y - half)) / side, -glm::dot(f.origin, f.n), 1.0f);
    map.uvFromWorld = uv;
    map.size = in.settings.size;
    map.occlusion.assign(size_t(map.size) * size_t(map.size), 0.0f);

    const int strata = std::max(1, int(std::lround(std::sqrt(double(in.settings.raysPerTexel)))));
    // Rays leave the plane at the RayScene's offset, in world units (its own are the model's).
    const float lift = rays.originOffset() * std::cbrt(std::abs(det));
    const float reach = 4.0f * (side + top); // past every triangle, in world units
    const glm::mat3 directionToModel(worldToModel);
    const auto cancelled = [&] { return control.cancel && control.cancel->load(std::memory_order_relaxed); };
    const auto bakeRows = [&](int first, int step) {
        for (int row = first; row < map.size; row += step) {
            for (int col = 0; col < map.size; ++col) {
                if (cancelled())
                    return; // checked per texel, so a new pose stops a stale bake within one texel of rays
                const float u = (float(col) + 0.5f) / float(map.size), v = (float(row) + 0.5f) / float(map.size);
                const glm::vec3 p = f.origin + f.ex * (centre.x - half + u * side) + f.ez * (centre.y - half + v * side) +
                                    f.n * lift;
                const std::uint32_t seed = hash(std::uint32_t(row * map.size + col) * 2654435761u + 1u);
                const float shiftX = unitFloat(seed), shiftY = unitFloat(hash(seed));
                int blocked = 0;
                for (int i = 0; i < strata; ++i)
                    for (int j = 0; j < strata; ++j) {
                        const float a = (float(i) + shiftX) / float(strata), b = (float(j) + shiftY) / float(strata);
                        const float r = std::sqrt(std::min(a, 1.0f)), phi = 6.28318530718f * std::min(b, 1.0f);
                        const float z = std::sqrt(std::max(0.0f, 1.0f - r * r));
                        const glm::vec3 dir = f.ex * (r * std::cos(phi)) + f.ez * (r * std::sin(phi)) + f.n * z;
                        // In model space: t along the transformed direction is still world distance.
                        blocked += rays.occluded(glm::vec3(worldToModel * glm::vec4(p, 1.0f)), directionToModel * dir,
                                                 reach);
                    }
                map.occlusion[size_t(row) * size_t(map.size) + size_t(col)] = float(blocked) / float(strata * strata);
            }
            if (control.rowDone)
                control.rowDone();
        }
    };
    // A helper that cannot start leaves its rows to this thread; an exception in a helper is carried
    // here, after every helper has joined (a joinable thread unwound would terminate the process).
    std::mutex failureMutex;
    std::exception_ptr failure;
    const auto guardedRows = [&](int first, int stride) {
        try {
            bakeRows(first, stride);
        } catch (...) {
            const std::lock_guard lock(failureMutex);
            if (!failure)
                failure = std::current_exception();
        }
    };
    const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, 8);
    std::vector<std::thread> helpers;
    std::vector<int> unstarted;
    for (int t = 1; t < threads; ++t) {
        try {
            helpers.emplace_back(guardedRows, t, threads);
        } catch (const std::system_error&) {
            unstarted.push_back(t);
        }
    }
    guardedRows(0, threads);
    for (int t : unstarted)
        guardedRows(t, threads);
    for (std::thread& t : helpers)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
    if (cancelled())
        return {};
    return map;
}

float sampleGroundOcclusion(const GroundOcclusionMap& map, const glm::vec3& worldPosition)
{
    if (map.empty())
        return 0.0f;
    const glm::vec4 q = map.uvFromWorld * glm::vec4(worldPosition, 1.0f);
    // Bilinear between texel centres, with a border of 0 beyond the edge texels (GL_CLAMP_TO_BORDER).
    const float x = q.x * float(map.size) - 0.5f, y = q.y * float(map.size) - 0.5f;
    if (!(x > -1.0f && y > -1.0f && x < float(map.size) && y < float(map.size)))
        return 0.0f;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float fx = x - float(x0), fy = y - float(y0);
    const auto texel = [&](int c, int r) {
        return c < 0 || r < 0 || c >= map.size || r >= map.size ? 0.0f
                                                               : map.occlusion[size_t(r) * size_t(map.size) + size_t(c)];
    };
    return (1.0f - fy) * ((1.0f - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
           fy * ((1.0f - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

} // namespace lookbench::render
