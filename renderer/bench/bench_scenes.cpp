#include "bench/bench_scenes.h"

#include "display/display_image.h"
#include "geometry/primitives.h"
#include "math/lat_long.h"
#include "scene/camera.h"
#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace lookbench::bench {
namespace {

constexpr int kGridSide = 7;
constexpr float kGridSpacing = 2.5f;
constexpr int kModelVertices = 709; // 2 * 708^2 = 1,002,528 triangles

void computeBounds(ModelData& model)
{
    bool first = true;
    for (const ModelInstance& inst : model.instances) {
        const MeshData& mesh = model.primitives[size_t(inst.primitive)].mesh;
        glm::vec3 lo, hi;
        transformBounds(inst.world, mesh.boundsMin, mesh.boundsMax, &lo, &hi);
        model.boundsMin = first ? lo : glm::min(model.boundsMin, lo);
        model.boundsMax = first ? hi : glm::max(model.boundsMax, hi);
        first = false;
    }
}

} // namespace

const char* benchSceneName(BenchScene s)
{
    switch (s) {
    case BenchScene::Sphere: return "sphere";
    case BenchScene::PlaneParallax: return "plane_parallax";
    case BenchScene::SphereGrid: return "grid_7x7";
    case BenchScene::MillionTriangles: return "model_1m";
    }
    return "?";
}

std::vector<BenchScene> allBenchScenes()
{
    return {BenchScene::Sphere, BenchScene::PlaneParallax, BenchScene::SphereGrid, BenchScene::MillionTriangles};
}

ModelData makeSphereGridModel()
{
    ModelData model;
    model.path = "sphere grid 7x7";
    const MeshData sphere = makeUvSphere(1.0f, 64, 64);
    for (int row = 0; row < kGridSide; ++row)
        for (int col = 0; col < kGridSide; ++col) {
            ModelMaterial m;
            m.material.baseColor = glm::vec3(0.5f, 0.0f, 0.0f);
            m.baseColorFactor = glm::vec4(0.5f, 0.0f, 0.0f, 1.0f);
            m.material.metallic = float(row) / float(kGridSide);
            m.material.roughness = std::clamp(float(col) / float(kGridSide), 0.05f, 1.0f);
            model.materials.push_back(m);
            ModelPrimitive p;
            p.mesh = sphere;
            p.material = int(model.materials.size()) - 1;
            p.name = "sphere " + std::to_string(row) + "," + std::to_string(col);
            model.primitives.push_back(std::move(p));
            ModelInstance inst;
            inst.primitive = int(model.primitives.size()) - 1;
            const float half = float(kGridSide / 2);
            inst.world = glm::translate(glm::mat4(1.0f), glm::vec3((float(col) - half) * kGridSpacing,
                                                                   (float(row) - half) * kGridSpacing, -2.0f));
            model.instances.push_back(inst);
        }
    computeBounds(model);
    return model;
}

ModelData makeHeightFieldModel(int n)
{
    MeshData mesh;
    mesh.vertices.reserve(size_t(n) * size_t(n));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const float x = float(j) / float(n - 1), z = float(i) / float(n - 1);
            Vertex v;
            v.position = {x, 0.05f * std::sin(20.0f * x) * std::cos(15.0f * z), z};
            const float dx = 0.05f * 20.0f * std::cos(20.0f * x) * std::cos(15.0f * z);
            const float dz = -0.05f * 15.0f * std::sin(20.0f * x) * std::sin(15.0f * z);
            v.normal = glm::normalize(glm::vec3(-dx, 1.0f, -dz));
            v.uv0 = {x * 4.0f, z * 4.0f};
            mesh.vertices.push_back(v);
        }
    mesh.indices.reserve(size_t(n - 1) * size_t(n - 1) * 6);
    for (int i = 0; i + 1 < n; ++i)
        for (int j = 0; j + 1 < n; ++j) {
            const auto a = std::uint32_t(i * n + j), b = a + 1, c = a + std::uint32_t(n), d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
    mesh.boundsMin = {0.0f, -0.05f, 0.0f};
    mesh.boundsMax = {1.0f, 0.05f, 1.0f};
    ModelData model;
    model.path = "height field " + std::to_string(n) + "x" + std::to_string(n);
    model.primitives.push_back({std::move(mesh), -1, "height field"});
    ModelInstance inst;
    inst.primitive = 0;
    // Centred and 3 units wide, like the ground plane.
    inst.world = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(-1.5f, -1.0f, -1.5f)), glm::vec3(3.0f));
    model.instances.push_back(inst);
    computeBounds(model);
    return model;
}

BenchSceneSetup makeBenchScene(BenchScene which, const std::string& heightMapPath, float aspect)
{
    BenchSceneSetup setup;
    SceneDescription& s = setup.scene;
    s.material.roughness = 0.35f;
    s.material.metallic = 0.5f;
    switch (which) {
    case BenchScene::Sphere:
        break;
    case BenchScene::PlaneParallax:
        s.objects.showSphere = false;
        s.objects.showPlane = true;
        s.material.texture(TextureSlot::Height) = TextureRef{heightMapPath, TextureColorSpace::Raw, {}};
        s.camera.target = s.objects.planeTransform.position;
        s.camera.pitchDegrees = 35.0f;
        s.camera.distance = 3.0f;
        break;
    case BenchScene::SphereGrid: {
        s.objects.showSphere = false;
        s.objects.showModel = true;
        s.objects.applyMaterialToModel = false;
        setup.model = std::make_shared<const ModelData>(makeSphereGridModel());
        s.camera.target = glm::vec3(0.0f, 0.0f, -2.0f);
        s.camera.distance = 5.0f;
        s.camera.yawDegrees = 0.0f;
        s.camera.pitchDegrees = 0.0f;
        s.camera.fovYDegrees = 45.0f;
        s.camera.nearPlane = 0.1f;
        s.camera.farPlane = 100.0f;
        const glm::vec3 positions[4] = {{-10, 10, 10}, {10, 10, 10}, {-10, -10, 10}, {10, -10, 10}};
        s.light.position = positions[0];
        s.light.color = glm::vec3(1.0f);
        s.light.intensity = 300.0f;
        for (int i = 1; i < 4; ++i) {
            PointLight l = s.light;
            l.position = positions[i];
            s.extraLights.push_back(l);
        }
        break;
    }
    case BenchScene::MillionTriangles: {
        s.objects.showSphere = false;
        s.objects.showModel = true;
        s.objects.applyMaterialToModel = true;
        setup.model = std::make_shared<const ModelData>(makeHeightFieldModel(kModelVertices));
        frameBounds(s.camera, setup.model->boundsMin, setup.model->boundsMax, aspect);
        break;
    }
    }
    return setup;
}

std::string writeBenchHeightMap(const std::string& path, int size)
{
    std::vector<float> rgb(size_t(size) * size_t(size) * 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // 8 x 8 round bumps: height 1 at each cell centre falling to 0 at its corners.
            const float u = std::fmod(8.0f * (float(x) + 0.5f) / float(size), 1.0f) - 0.5f;
            const float v = std::fmod(8.0f * (float(y) + 0.5f) / float(size), 1.0f) - 0.5f;
            const float h = std::clamp(1.0f - 2.0f * std::sqrt(u * u + v * v), 0.0f, 1.0f);
            for (int c = 0; c < 3; ++c)
                rgb[(size_t(y) * size_t(size) + size_t(x)) * 3 + size_t(c)] = h;
        }
    return writePng8(path, size, size, rgb.data());
}

HdrImage makeSunSky(float sunRadiance)
{
    const float sunElevation = glm::radians(30.0f), sunCos = std::cos(glm::radians(0.6f));
    const glm::vec3 sun(std::cos(sunElevation), std::sin(sunElevation), 0.0f); // toward +X
    const int width = 1024, height = 512;
    return makeHdrImage(width, height, [&](int x, int y) {
        const glm::vec3 d(latLongPixelDirection(x, y, width, height)); // CONVENTIONS.md mapping
        const float sky = 0.6f + 0.4f * d.y;
        return glm::dot(d, sun) > sunCos ? glm::vec3(sunRadiance) : glm::vec3(sky * 0.6f, sky * 0.8f, sky);
    });
}

} // namespace lookbench::bench
