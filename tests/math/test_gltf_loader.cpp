// glTF loading of valid files: containers, node hierarchy, scenes, cameras, primitive modes,
// tangents only where a normal map needs them, progress and cancel, blend sorting, memory estimate.
#include "gltf/gltf_loader.h"
#include "support/test_support.h"
#include "test_gltf_fixtures.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QTest>

#include <thread>

using namespace lookbench;
using lookbench::test::near;
using namespace gltftest;

namespace {

ModelData loadOk(const std::string& path, const GltfLoadOptions& options = {})
{
    std::string error;
    auto model = loadGltf(path, options, &error);
    if (!model)
        qFatal("unexpected load failure: %s", error.c_str());
    return std::move(*model);
}


std::string joined(const std::vector<std::string>& lines)
{
    std::string s;
    for (const auto& l : lines)
        s += l + "\n";
    return s;
}

} // namespace

class GltfLoaderTest : public QObject {
    Q_OBJECT
private slots:
    void loadsQuadFromEveryContainer()
    {
        test::TempDir dir;
        for (Container c : {Container::Embedded, Container::ExternalBin, Container::Glb}) {
            const ModelData m = loadOk(quadModel().write(dir.path(), "quad", c));
            QVERIFY2(m.warnings.empty(), joined(m.warnings).c_str());
            QCOMPARE(m.primitives.size(), size_t(1));
            QCOMPARE(m.instances.size(), size_t(1));
            const MeshData& mesh = m.primitives[0].mesh;
            QCOMPARE(mesh.vertices.size(), size_t(4));
            QCOMPARE(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
            QCOMPARE(mesh.mode, PrimitiveMode::Triangles);
            QVERIFY(near(mesh.vertices[2].position, {1, 1, 0}));
            QVERIFY(near(mesh.vertices[2].normal, {0, 0, 1}));
            QCOMPARE(mesh.vertices[2].uv0, glm::vec2(1, 0));
            QVERIFY(!mesh.hasTangents); // no normal map: no tangents
            QVERIFY(near(m.boundsMin, {0, 0, 0}) && near(m.boundsMax, {1, 1, 0}));
            QCOMPARE(m.primitives[0].name, std::string("mesh 0 ('Quad') primitive 0"));
            QCOMPARE(m.primitives[0].material, -1);
        }
    }

    void flattensTrsAndMatrixHierarchy()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["nodes"][0]["scale"] = {2, 2, 2};
        // Parent: translate (1, 2, 3), rotate 90 degrees about +Y (quaternion x, y, z, w).
        const float h = std::sqrt(0.5f);
        b.addNode({{"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}, {"children", {0}}});
        // A second instance of the mesh through a matrix node (column-major: translation in 12..14).
        b.addNode({{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1}}});
        b.doc["scenes"][0]["nodes"] = {1, 2};
        const ModelData m = loadOk(b.write(dir.path(), "tree"));
        QCOMPARE(m.instances.size(), size_t(2));
        QCOMPARE(m.primitives.size(), size_t(1)); // one mesh used twice is built once
        // Local (1, 1, 0) -> scale 2 -> (2, 2, 0) -> rotate about Y by 90: x -> -z -> (0, 2, -2) -> +t.
        const glm::vec3 p = glm::vec3(m.instances[0].world * glm::vec4(1, 1, 0, 1));
        QVERIFY2(near(p, {1, 4, 1}, 1e-5f), qPrintable(QString("%1 %2 %3").arg(p.x).arg(p.y).arg(p.z)));
        const glm::vec3 q = glm::vec3(m.instances[1].world * glm::vec4(1, 1, 0, 1));
        QVERIFY(near(q, {11, 1, 0}));
        QVERIFY(!m.instances[0].mirrored);
        // World bounds: the first instance spans x = 1, y in [2, 4], z in [1, 3]; the second x in [10, 11],
        // y in [0, 1], z = 0.
        QVERIFY2(near(m.boundsMin, {1, 0, 0}, 1e-5f) && near(m.boundsMax, {11, 4, 3}, 1e-5f),
                 qPrintable(QString("%1 %2 %3 / %4 %5 %6").arg(m.boundsMin.x).arg(m.boundsMin.y).arg(m.boundsMin.z)
                                .arg(m.boundsMax.x).arg(m.boundsMax.y).arg(m.boundsMax.z)));
        const ModelFraming f = frameModel(m, 60.0f);
        QVERIFY(near(f.target, {6, 2, 1.5f}, 1e-5f));
        QCOMPARE(f.distance, f.radius / std::sin(glm::radians(30.0f)));
    }

    void negativeScaleIsMirrored()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["nodes"][0]["scale"] = {-1, 1, 1};
        const ModelData m = loadOk(b.write(dir.path(), "mirror"));
        QVERIFY(m.instances[0].mirrored);
    }

    void defaultSceneElseFirst()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.addMesh({b.primitive({0, 0, 0, 5, 0, 0, 0, 5, 0}, {}, {}, {})}, "Big");
        b.addNode({{"mesh", 1}});
        b.add("scenes", {{"nodes", {1}}, {"name", "Second"}});
        b.doc["scene"] = 1;
        ModelData m = loadOk(b.write(dir.path(), "scenes"));
        QCOMPARE(m.sceneName, std::string("Second"));
        QCOMPARE(m.primitives.size(), size_t(1)); // the unused mesh 0 is left out
        QCOMPARE(m.primitives[0].name, std::string("mesh 1 ('Big') primitive 0"));
        b.doc.erase("scene");
        m = loadOk(b.write(dir.path(), "scenes"));
        QCOMPARE(m.sceneName, std::string("scene 0"));
        QCOMPARE(m.primitives[0].name, std::string("mesh 0 ('Quad') primitive 0"));
    }

    void listsCameras()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.add("cameras", {{"type", "perspective"}, {"name", "Main"},
                          {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}});
        b.add("cameras", {{"type", "orthographic"},
                          {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}});
        const ModelData m = loadOk(b.write(dir.path(), "cams"));
        QCOMPARE(m.cameras, (std::vector<std::string>{"Main (perspective, yfov 28.65 deg)",
                                                      "camera 1 (orthographic, xmag 2, ymag 1)"}));
    }

    void convertsStripsFansLinesAndPoints()
    {
        test::TempDir dir;
        Builder b;
        const std::vector<float> pos = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0};
        std::vector<json> prims;
        for (int mode : {0, 1, 2, 3, 5, 6})
            prims.push_back(b.primitive(pos, {}, {}, {}, mode));
        b.addMesh(prims);
        b.addNode({{"mesh", 0}});
        b.addScene({0});
        const ModelData m = loadOk(b.write(dir.path(), "modes"));
        QCOMPARE(m.primitives.size(), size_t(6));
        QCOMPARE(m.primitives[0].mesh.mode, PrimitiveMode::Points);
        QCOMPARE(m.primitives[0].mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
        QCOMPARE(m.primitives[1].mesh.mode, PrimitiveMode::Lines); // LINES: the 5th index is dropped
        QCOMPARE(m.primitives[1].mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 3}));
        QCOMPARE(m.primitives[2].mesh.indices, (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3, 3, 4, 4, 0})); // loop
        QCOMPARE(m.primitives[3].mesh.indices, (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3, 3, 4}));       // strip
        // glTF strip: triangle i is (v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]): (0 1 2), (1 3 2), (2 3 4).
        QCOMPARE(m.primitives[4].mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
        // Fan: (1 2 0), (2 3 0), (3 4 0).
        QCOMPARE(m.primitives[5].mesh.indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
        QCOMPARE(m.primitives[4].mesh.mode, PrimitiveMode::Triangles);
        // Strip and fan are wound counter-clockwise seen from +Z, so the computed normals face +Z.
        QVERIFY(near(m.primitives[4].mesh.vertices[1].normal, {0, 0, 1}));
        QVERIFY(near(m.primitives[5].mesh.vertices[1].normal, {0, 0, 1}));
        QCOMPARE(m.warnings, (std::vector<std::string>{
                                 "mesh 0 primitive 1: LINES has an odd index count 5; the last one was dropped"}));
    }

    void tangentsOnlyWithNormalMap()
    {
        test::TempDir dir;
        writePng(dir.file("n.png"), 1, 1, {128, 128, 255, 255});
        Builder b = quadModel();
        b.add("images", {{"uri", "n.png"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", {{"normalTexture", {{"index", 0}}}});
        b.add("materials", json::object());
        // Second primitive (same geometry) with the plain material.
        b.doc["meshes"][0]["primitives"].push_back(b.doc["meshes"][0]["primitives"][0]);
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        b.doc["meshes"][0]["primitives"][1]["material"] = 1;
        ModelData m = loadOk(b.write(dir.path(), "nm"));
        QVERIFY(m.primitives[0].mesh.hasTangents);
        QVERIFY(!m.primitives[1].mesh.hasTangents);
        for (const Vertex& v : m.primitives[0].mesh.vertices)
            QCOMPARE(v.tangent, glm::vec4(1, 0, 0, 1)); // dP/du = +X, image top at +Y: not mirrored
        GltfLoadOptions noTangents;
        noTangents.generateTangentsForNormalMaps = false;
        m = loadOk(b.write(dir.path(), "nm"), noTangents);
        QVERIFY(!m.primitives[0].mesh.hasTangents);
    }

    void fileTangentsAreKeptAndNormalised()
    {
        test::TempDir dir;
        writePng(dir.file("n.png"), 1, 1, {128, 128, 255, 255});
        Builder b = quadModel();
        b.doc["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] =
            b.addFloats({0, 2, 0, -5, 0, 2, 0, -5, 0, 2, 0, -5, 0, 2, 0, -5}, "VEC4", 4);
        b.add("images", {{"uri", "n.png"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", {{"normalTexture", {{"index", 0}}}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        const ModelData m = loadOk(b.write(dir.path(), "tan"));
        QCOMPARE(m.primitives[0].mesh.vertices[0].tangent, glm::vec4(0, 1, 0, -1));
    }

    void progressAndCancel()
    {
        test::TempDir dir;
        const std::string path = quadModel().write(dir.path(), "p");
        std::vector<float> seen;
        GltfLoadOptions options;
        options.progress = [&](float f) { seen.push_back(f); };
        loadOk(path, options);
        QVERIFY(seen.size() >= 3);
        QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        QCOMPARE(seen.back(), 1.0f);

        // Off the calling thread, as the editor does, with the flag already raised.
        std::atomic<bool> cancel{true};
        options.cancel = &cancel;
        std::string error;
        bool loaded = true;
        std::thread worker([&] { loaded = loadGltf(path, options, &error).has_value(); });
        worker.join();
        QVERIFY(!loaded);
        QCOMPARE(error, path + ": loading was cancelled");
    }

    void sortsBlendInstancesBackToFront()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.add("materials", {{"alphaMode", "BLEND"}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        b.addMesh({b.primitive(kQuadPositions, kQuadNormals, kQuadUvs, kQuadIndices)}, "Opaque");
        b.doc["nodes"][0]["translation"] = {0, 0, -5};
        b.addNode({{"mesh", 0}, {"translation", {0, 0, -1}}});
        b.addNode({{"mesh", 1}, {"translation", {0, 0, -9}}});
        b.addNode({{"mesh", 0}, {"translation", {0, 0, -3}}});
        b.doc["scenes"][0]["nodes"] = {0, 1, 2, 3};
        const ModelData m = loadOk(b.write(dir.path(), "blend"));
        QCOMPARE(m.instances.size(), size_t(4));
        QCOMPARE(sortBlendInstances(m, glm::vec3(0.5f, 0.5f, 10.0f)), (std::vector<int>{0, 3, 1}));
        QCOMPARE(sortBlendInstances(m, glm::vec3(0.5f, 0.5f, -20.0f)), (std::vector<int>{1, 3, 0}));
    }

    void estimatesGpuBytes()
    {
        test::TempDir dir;
        writePng(dir.file("c.png"), 4, 2, std::vector<std::uint8_t>(4 * 2 * 4, 200));
        Builder b = quadModel();
        b.add("images", {{"uri", "c.png"}});
        b.add("samplers", {{"minFilter", 9729}});
        b.add("textures", {{"source", 0}, {"sampler", 0}});
        b.add("textures", {{"source", 0}});
        b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                            {"emissiveTexture", {{"index", 1}}}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        const ModelData m = loadOk(b.write(dir.path(), "bytes"));
        QVERIFY2(m.warnings.empty(), joined(m.warnings).c_str());
        QCOMPARE(m.textures.size(), size_t(2));
        QVERIFY(m.textures[0].image == m.textures[1].image); // one image, two samplers: pixels shared
        // 4 vertices * 56 B + 6 indices * 4 B, plus the 4x2 RGBA8 image once (the first texture that
        // names it has no mipmaps: 32 B).
        QCOMPARE(sizeof(Vertex), size_t(56));
        QCOMPARE(m.gpuBytesEstimate(), size_t(4 * 56 + 6 * 4 + 32));
        QCOMPARE(m.textures[0].mipmaps, false);
        QCOMPARE(m.textures[0].srgb, true);
        QCOMPARE(m.textures[1].mipmaps, true);
        QCOMPARE(m.triangleCount(), size_t(2));
    }
};

QTEST_GUILESS_MAIN(GltfLoaderTest)
#include "test_gltf_loader.moc"
