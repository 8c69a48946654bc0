#include "render/ray_scene.h"

#include "scene/transform.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

namespace lookbench::render {
namespace {
// |o|^2 - 1 below this in the sphere's unit space: the origin is on the sphere (see the header).
constexpr float kOnSphere = 3e-3f;

glm::vec3 point(const glm::mat4& m, const glm::vec3& p)
{
    return glm::vec3(m * glm::vec4(p, 1.0f));
}
glm::vec3 vector(const glm::mat4& m, const glm::vec3& v)
{
    return glm::mat3(m) * v;
}

std::atomic<int> g_modelRaysBuilt{0};
} // namespace

std::shared_ptr<const ModelRays> buildModelRays(const ModelData& model, const std::atomic<bool>* cancel)
{
    const auto stopped = [cancel] { return cancel && cancel->load(std::memory_order_relaxed); };
    g_modelRaysBuilt.fetch_add(1);
    auto out = std::make_shared<ModelRays>();
    std::vector<BvhTriangle> triangles;
    bool any = false;
    for (const ModelInstance& inst : model.instances) {
        if (stopped())
            return nullptr;
        if (inst.primitive < 0 || std::size_t(inst.primitive) >= model.primitives.size())
            continue;
        const ModelPrimitive& prim = model.primitives[std::size_t(inst.primitive)];
        if (prim.mesh.mode != PrimitiveMode::Triangles)
            continue;
        const glm::mat3 normals = normalMatrix(inst.world);
        const glm::vec3 color = prim.material >= 0 && std::size_t(prim.material) < model.materials.size()
                                    ? glm::vec3(model.materials[std::size_t(prim.material)].baseColorFactor)
                                    : glm::vec3(1.0f); // glTF's default material
        const auto& v = prim.mesh.vertices;
        const auto& idx = prim.mesh.indices;
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
            if (idx[i] >= v.size() || idx[i + 1] >= v.size() || idx[i + 2] >= v.size())
                continue;
            BvhTriangle t{point(inst.world, v[idx[i]].position), point(inst.world, v[idx[i + 1]].position),
                          point(inst.world, v[idx[i + 2]].position)};
            const glm::vec3 lo = glm::min(t.a, glm::min(t.b, t.c)), hi = glm::max(t.a, glm::max(t.b, t.c));
            out->lo = any ? glm::min(out->lo, lo) : lo;
            out->hi = any ? glm::max(out->hi, hi) : hi;
            any = true;
            triangles.push_back(t);
            for (int k = 0; k < 3; ++k)
                out->normals.push_back(normals * v[idx[i + std::size_t(k)]].normal);
            out->ownColors.push_back(color);
        }
    }
    out->bvh = TriangleBvh(triangles, cancel);
    return stopped() ? nullptr : out;
}

int modelRaysBuilt()
{
    return g_modelRaysBuilt.load();
}

RayScene::RayScene(const SceneDescription& scene, const ModelData* model)
    : RayScene(scene, model && scene.objects.showModel ? buildModelRays(*model) : nullptr)
{
}

RayScene::RayScene(const SceneDescription& scene, std::shared_ptr<const ModelRays> model)
{
    glm::vec3 lo(0.0f), hi(0.0f);
    bool any = false;
    const auto grow = [&](const glm::vec3& a, const glm::vec3& b) {
        lo = any ? glm::min(lo, a) : a;
        hi = any ? glm::max(hi, b) : b;
        any = true;
    };
    m_sphere = scene.objects.showSphere;
    m_sphereToWorld = toMatrix(scene.objects.sphereTransform);
    m_sphereFromWorld = glm::inverse(m_sphereToWorld);
    m_sphereColor = scene.material.baseColor;
    if (m_sphere) {
        glm::vec3 a, b;
        transformBounds(m_sphereToWorld, glm::vec3(-1.0f), glm::vec3(1.0f), &a, &b);
        grow(a, b);
    }
    m_plane = scene.objects.showPlane;
    m_planeToWorld = toMatrix(scene.objects.planeTransform);
    m_planeFromWorld = glm::inverse(m_planeToWorld);
    if (m_plane) {
        glm::vec3 a, b;
        transformBounds(m_planeToWorld, glm::vec3(-0.5f, 0.0f, -0.5f), glm::vec3(0.5f, 0.0f, 0.5f), &a, &b);
        grow(a, b);
    }
    if (model && scene.objects.showModel && !model->bvh.empty()) {
        m_model = std::move(model);
        m_modelToWorld = toMatrix(scene.objects.modelTransform);
        m_modelFromWorld = glm::inverse(m_modelToWorld);
        m_modelNormals = normalMatrix(m_modelToWorld);
        m_modelMoved = m_modelToWorld != glm::mat4(1.0f);
        m_modelInEditedMaterial = scene.objects.applyMaterialToModel;
        glm::vec3 a, b;
        transformBounds(m_modelToWorld, m_model->lo, m_model->hi, &a, &b);
        grow(a, b);
    }
    // Offsets for secondary rays, relative to the scene's size: float positions carry ~1e-7 of it.
    const float extent = any ? std::max(glm::length(hi - lo), 1e-3f) : 1.0f;
    m_originOffset = 1e-4f * extent;
    m_tMin = 1e-5f * extent;
}

const TriangleBvh& RayScene::bvh() const
{
    static const TriangleBvh none;
    return m_model ? m_model->bvh : none;
}

std::optional<float> RayScene::sphereHit(const glm::vec3& origin, const glm::vec3& direction, float tMax) const
{
    if (!m_sphere)
        return std::nullopt;
    const glm::vec3 o = point(m_sphereFromWorld, origin), d = vector(m_sphereFromWorld, direction);
    const float a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - 1.0f;
    if (c < kOnSphere || a <= 0.0f)
        return std::nullopt; // on or inside the sphere: it does not occlude (header)
    const float disc = b * b - a * c;
    if (disc < 0.0f)
        return std::nullopt;
    const float t = (-b - std::sqrt(disc)) / a;
    if (!(t > m_tMin && t < tMax))
        return std::nullopt;
    return t;
}

std::optional<float> RayScene::planeHit(const glm::vec3& origin, const glm::vec3& direction, float tMax) const
{
    if (!m_plane)
        return std::nullopt;
    const glm::vec3 o = point(m_planeFromWorld, origin), d = vector(m_planeFromWorld, direction);
    if (std::abs(d.y) < 1e-30f)
        return std::nullopt;
    const float t = -o.y / d.y;
    if (!(t > m_tMin && t < tMax))
        return std::nullopt;
    const glm::vec3 p = o + t * d;
    if (std::abs(p.x) > 0.5f || std::abs(p.z) > 0.5f)
        return std::nullopt;
    return t;
}

std::optional<RaySceneHit> RayScene::closestHit(const glm::vec3& origin, const glm::vec3& direction, float tMax) const
{
    std::optional<RaySceneHit> best;
    if (auto t = sphereHit(origin, direction, tMax)) {
        RaySceneHit h;
        h.t = *t;
        h.object = RayObject::Sphere;
        h.position = origin + *t * direction;
        h.normal = glm::normalize(normalMatrix(m_sphereToWorld) * point(m_sphereFromWorld, h.position));
        h.baseColor = m_sphereColor;
        best = h;
    }
    if (auto t = planeHit(origin, direction, best ? best->t : tMax)) {
        RaySceneHit h;
        h.t = *t;
        h.object = RayObject::Plane;
        h.position = origin + *t * direction;
        h.normal = glm::normalize(normalMatrix(m_planeToWorld) * glm::vec3(0.0f, 1.0f, 0.0f));
        h.baseColor = m_sphereColor; // the plane shows the edited material too
        best = h;
    }
    if (!m_model)
        return best;
    const glm::vec3 o = m_modelMoved ? point(m_modelFromWorld, origin) : origin;
    const glm::vec3 d = m_modelMoved ? vector(m_modelFromWorld, direction) : direction;
    if (auto tri = m_model->bvh.closestHit(o, d, m_tMin, best ? best->t : tMax)) {
        RaySceneHit h;
        h.t = tri->t;
        h.object = RayObject::Model;
        h.position = origin + tri->t * direction;
        const std::size_t n = std::size_t(tri->triangle) * 3;
        const std::vector<glm::vec3>& normals = m_model->normals;
        const glm::vec3 normal =
            m_modelNormals * ((1.0f - tri->u - tri->v) * normals[n] + tri->u * normals[n + 1] + tri->v * normals[n + 2]);
        h.normal = glm::dot(normal, normal) > 0.0f ? glm::normalize(normal) : glm::vec3(0.0f, 1.0f, 0.0f);
        h.baseColor = m_modelInEditedMaterial ? m_sphereColor : m_model->ownColors[tri->triangle];
        best = h;
    }
    return best;
}

bool RayScene::occluded(const glm::vec3& origin, const glm::vec3& direction, float tMax) const
{
    if (sphereHit(origin, direction, tMax) || planeHit(origin, direction, tMax))
        return true;
    if (!m_model)
        return false;
    if (!m_modelMoved)
        return m_model->bvh.anyHit(origin, direction, m_tMin, tMax);
    return m_model->bvh.anyHit(point(m_modelFromWorld, origin), vector(m_modelFromWorld, direction), m_tMin, tMax);
}

RaySceneUniforms RayScene::uniforms() const
{
    RaySceneUniforms u;
    u.sphereFromWorld = m_sphereFromWorld;
    u.planeFromWorld = m_planeFromWorld;
    u.shapes = glm::uvec4(m_sphere ? 1u : 0u, m_plane ? 1u : 0u, std::uint32_t(bvh().nodes().size()), 0u);
    u.ray = glm::vec4(m_originOffset, m_tMin, 0.0f, 0.0f);
    u.modelFromWorld = m_modelFromWorld;
    return u;
}

std::vector<glm::vec4> RayScene::packedNodes() const
{
    std::vector<glm::vec4> out;
    out.reserve(bvh().nodes().size() * 2);
    for (const BvhNode& n : bvh().nodes()) {
        // The indices travel as float bit patterns (floatBitsToUint in the shader).
        float right, count;
        std::memcpy(&right, &n.rightOrFirst, sizeof(float));
        std::memcpy(&count, &n.count, sizeof(float));
        out.emplace_back(n.boundsMin, right);
        out.emplace_back(n.boundsMax, count);
    }
    return out;
}

std::vector<glm::vec4> RayScene::packedTriangles() const
{
    std::vector<glm::vec4> out;
    out.reserve(bvh().triangles().size() * 3);
    for (const BvhTriangle& t : bvh().triangles()) {
        out.emplace_back(t.a, 0.0f);
        out.emplace_back(t.b, 0.0f);
        out.emplace_back(t.c, 0.0f);
    }
    return out;
}

} // namespace lookbench::render
