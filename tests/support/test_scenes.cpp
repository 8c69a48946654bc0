#include "support/test_scenes.h"

#include "geometry/primitives.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdint>
#include <utility>

namespace lookbench::test {

SceneDescription bareScene()
{
    SceneDescription s;
    s.light.enabled = false;
    s.camera.pitchDegrees = 0.0f;
    s.camera.yawDegrees = 0.0f;
    s.objects.showPlane = false;
    s.objects.showModel = false;
    return s;
}

std::shared_ptr<ModelData> quadModel(AlphaMode mode, float alpha, bool doubleSided, bool facingAway)
{
    auto m = std::make_shared<ModelData>();
    ModelPrimitive p;
    p.mesh = makeGroundPlane(1, 1.0f);
    p.material = 0;
    m->primitives.push_back(p);
    ModelMaterial mat;
    mat.material.baseColor = glm::vec3(0.0f);
    mat.material.emissiveColor = glm::vec3(1.0f);
    mat.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, alpha);
    mat.alphaMode = mode;
    mat.alphaCutoff = 0.5f;
    mat.doubleSided = doubleSided;
    m->materials.push_back(mat);
    ModelInstance inst;
    inst.primitive = 0;
    inst.world = glm::rotate(glm::mat4(1.0f), glm::radians(facingAway ? -90.0f : 90.0f), glm::vec3(1, 0, 0)) *
                 glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    m->instances.push_back(inst);
    m->boundsMin = glm::vec3(-1.0f, -1.0f, 0.0f);
    m->boundsMax = glm::vec3(1.0f, 1.0f, 0.0f);
    return m;
}

SceneDescription sphereOnGround(float radius, float height)
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.material.baseColor = glm::vec3(0.5f);
    s.material.roughness = 1.0f;
    s.objects.showSphere = true;
    s.objects.sphereTransform.position = glm::vec3(0.0f, height, 0.0f);
    s.objects.sphereTransform.scale = glm::vec3(radius);
    s.objects.showPlane = true;
    s.objects.planeTransform = Transform{};
    s.objects.planeTransform.scale = glm::vec3(12.0f, 1.0f, 12.0f);
    s.camera.target = glm::vec3(0.0f);
    s.camera.pitchDegrees = 55.0f;
    s.camera.distance = 4.0f;
    return s;
}

std::shared_ptr<ModelData> sphereMeshModel(float radius, const glm::vec3& centre, int segments, int rings)
{
    auto m = std::make_shared<ModelData>();
    ModelPrimitive p;
    p.mesh = makeUvSphere(radius, segments, rings);
    p.material = -1;
    m->primitives.push_back(p);
    ModelInstance inst;
    inst.primitive = 0;
    inst.world = glm::translate(glm::mat4(1.0f), centre);
    m->instances.push_back(inst);
    m->boundsMin = centre - glm::vec3(radius);
    m->boundsMax = centre + glm::vec3(radius);
    return m;
}

std::shared_ptr<ModelData> boxModel(const glm::vec3& lo, const glm::vec3& hi)
{
    MeshData mesh;
    // Each face: outward normal n, two in-plane axes u, v with u x v = n (counter-clockwise seen from outside).
    const glm::vec3 c = 0.5f * (lo + hi), e = 0.5f * (hi - lo);
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a)
        for (float sign : {-1.0f, 1.0f}) {
            const glm::vec3 n = sign * axes[a], u = axes[(a + 1) % 3] * sign, v = glm::cross(n, u);
            const auto base = std::uint32_t(mesh.vertices.size());
            for (auto [su, sv] : {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}}) {
                Vertex vert;
                vert.position = c + e * (n + su * u + sv * v);
                vert.normal = n;
                vert.uv0 = glm::vec2(0.5f * (su + 1.0f), 0.5f * (sv + 1.0f));
                mesh.vertices.push_back(vert);
            }
            for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
                mesh.indices.push_back(base + i);
        }
    mesh.boundsMin = lo;
    mesh.boundsMax = hi;
    auto m = std::make_shared<ModelData>();
    ModelPrimitive p;
    p.mesh = std::move(mesh);
    p.material = -1;
    m->primitives.push_back(p);
    ModelInstance inst;
    inst.primitive = 0;
    m->instances.push_back(inst);
    m->boundsMin = lo;
    m->boundsMax = hi;
    return m;
}

} // namespace lookbench::test
