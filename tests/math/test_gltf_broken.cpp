// Odd and broken glTF files: each must give the exact message naming the file and the problem, or
// load what is valid and list what was skipped. Never a crash, never a hang.
#include "gltf/gltf_loader.h"
#include "support/test_support.h"
#include "test_gltf_fixtures.h"

#include <QTest>

#include <cmath>
#include <filesystem>
#include <limits>

using namespace lookbench;
using namespace gltftest;

namespace {

std::string loadError(const std::string& path)
{
    std::string error;
    const auto model = loadGltf(path, {}, &error);
    return model ? std::string("(loaded)") : error;
}

std::vector<std::string> loadWarnings(const std::string& path, size_t* primitives = nullptr)
{
    std::string error;
    const auto model = loadGltf(path, {}, &error);
    if (!model)
        return {"(failed) " + error};
    if (primitives)
        *primitives = model->primitives.size();
    return model->warnings;
}

std::string writeText(const test::TempDir& dir, const std::string& name, const std::string& text)
{
    const std::string path = dir.file(name);
    test::writeTextFile(path, text);
    return path;
}

} // namespace

class GltfBrokenTest : public QObject {
    Q_OBJECT
private slots:
    void indexOutOfRange()
    {
        test::TempDir dir;
        Builder b;
        b.addMesh({b.primitive(kQuadPositions, kQuadNormals, {}, {0, 1, 7})}, "Quad");
        b.addNode({{"mesh", 0}});
        b.addScene({0});
        const std::string path = b.write(dir.path(), "idx");
        QCOMPARE(loadError(path), path + ": nothing could be loaded: mesh 0 ('Quad') primitive 0 was skipped: index 7 "
                                         "(at position 2) is out of range: POSITION has 4 vertices");
    }

    void partialLoadKeepsValidPrimitives()
    {
        test::TempDir dir;
        Builder b;
        b.addMesh({b.primitive(kQuadPositions, kQuadNormals, {}, kQuadIndices),
                   b.primitive(kQuadPositions, kQuadNormals, {}, {0, 1, 9})});
        b.addNode({{"mesh", 0}});
        b.addScene({0});
        size_t prims = 0;
        QCOMPARE(loadWarnings(b.write(dir.path(), "partial"), &prims),
                 (std::vector<std::string>{"mesh 0 primitive 1 was skipped: index 9 (at position 2) is out of range: "
                                           "POSITION has 4 vertices"}));
        QCOMPARE(prims, size_t(1));
    }

    void accessorPastItsBufferView()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["accessors"][0]["count"] = 5; // 5 VEC3 floats = 60 bytes in a 48-byte view
        const std::string path = b.write(dir.path(), "acc");
        QCOMPARE(loadError(path), path + ": nothing could be loaded: mesh 0 ('Quad') primitive 0 was skipped: "
                                         "POSITION: accessor 0 reads past the end of buffer view 0 (needs 60 bytes, "
                                         "the view has 48)");
        b.doc["accessors"][0]["count"] = 4;
        b.doc["accessors"][0]["byteOffset"] = 4;
        QCOMPARE(loadError(b.write(dir.path(), "acc")),
                 path + ": nothing could be loaded: mesh 0 ('Quad') primitive 0 was skipped: POSITION: accessor 0 "
                        "reads past the end of buffer view 0 (needs 52 bytes, the view has 48)");
    }

    void hugeCountIsRefused()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["accessors"][0]["count"] = 1000000000000LL;
        const std::string path = b.write(dir.path(), "huge");
        QCOMPARE(loadError(path), path + ": nothing could be loaded: mesh 0 ('Quad') primitive 0 was skipped: "
                                         "POSITION: accessor 0 has 1000000000000 elements, more than the limit of "
                                         "67108864");
        // Under the limit but past the buffer: the size arithmetic must not wrap around.
        b.doc["accessors"][0]["count"] = 60000000;
        QCOMPARE(loadError(b.write(dir.path(), "huge")),
                 path + ": nothing could be loaded: mesh 0 ('Quad') primitive 0 was skipped: POSITION: accessor 0 "
                        "reads past the end of buffer view 0 (needs 720000000 bytes, the view has 48)");
    }

    void strideSmallerThanElement()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["bufferViews"][0]["byteStride"] = 8;
        const std::string path = b.write(dir.path(), "stride");
        QCOMPARE(loadError(path), path + ": nothing could be loaded: mesh 0 ('Quad') primitive 0 was skipped: "
                                         "POSITION: buffer view 0 has byteStride 8, smaller than the 12-byte elements "
                                         "of accessor 0");
    }

    void bufferViewPastItsBuffer()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["bufferViews"][3]["byteLength"] = 4096; // the index view
        const std::string path = b.write(dir.path(), "view");
        QCOMPARE(loadError(path), path + ": nothing could be loaded: mesh 0 ('Quad') primitive 0 was skipped: "
                                         "indices: buffer view 3 (bytes 128 to 4224) lies outside buffer 0 (140 bytes)");
    }

    void missingBinFile()
    {
        test::TempDir dir;
        const std::string path = quadModel().write(dir.path(), "nobin", Container::ExternalBin);
        std::filesystem::remove(dir.file("nobin.bin"));
        QCOMPARE(loadError(path), path + ": not a valid glTF file: File not found : nobin.bin");
    }

    void missingImageLoadsWithoutTexture()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.add("images", {{"uri", "nothere.png"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        std::string error;
        const auto m = loadGltf(b.write(dir.path(), "noimg"), {}, &error);
        QVERIFY2(m.has_value(), error.c_str());
        QCOMPARE(m->materials.size(), size_t(1));
        QCOMPARE(m->materials[0].baseColor.texture, -1);
        QVERIFY(std::find(m->warnings.begin(), m->warnings.end(),
                          "image 0 ('nothere.png') was not loaded ('nothere.png': file not found); the base "
                          "colour texture of material 0 left out") != m->warnings.end());
    }

    void corruptImageLoadsWithoutTexture()
    {
        test::TempDir dir;
        writeText(dir, "bad.png", "\x89PNG this is not a png");
        Builder b = quadModel();
        b.add("images", {{"uri", "bad.png"}});
        b.add("textures", {{"source", 0}});
        b.add("materials", {{"normalTexture", {{"index", 0}}}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        const auto w = loadWarnings(b.write(dir.path(), "badimg"));
        QCOMPARE(w.size(), size_t(1));
        QVERIFY2(w[0].rfind("image 0 ('bad.png') was not loaded (cannot decode the png data", 0) == 0, w[0].c_str());
        QVERIFY2(w[0].find("); the normal texture of material 0 left out") != std::string::npos, w[0].c_str());
    }

    void nanAndInfPositions()
    {
        test::TempDir dir;
        for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
            std::vector<float> pos = kQuadPositions;
            pos[4] = bad;
            Builder b;
            b.addMesh({b.primitive(pos, kQuadNormals, {}, kQuadIndices)});
            b.doc["accessors"][0].erase("min"); // JSON cannot hold NaN
            b.doc["accessors"][0].erase("max");
            b.addNode({{"mesh", 0}});
            b.addScene({0});
            const std::string path = b.write(dir.path(), "nan");
            QCOMPARE(loadError(path), path + ": nothing could be loaded: mesh 0 primitive 0 was skipped: POSITION has "
                                             "a NaN or infinite value at vertex 1");
        }
    }

    void nonFiniteNormalsAndUvsAreRepaired()
    {
        test::TempDir dir;
        std::vector<float> normals = kQuadNormals, uvs = kQuadUvs;
        normals[3] = std::numeric_limits<float>::quiet_NaN();
        uvs[0] = std::numeric_limits<float>::infinity();
        Builder b;
        b.addMesh({b.primitive(kQuadPositions, normals, uvs, kQuadIndices)});
        b.addNode({{"mesh", 0}});
        b.addScene({0});
        std::string error;
        const auto m = loadGltf(b.write(dir.path(), "repair"), {}, &error);
        QVERIFY2(m.has_value(), error.c_str());
        QCOMPARE(m->warnings,
                 (std::vector<std::string>{
                     "mesh 0 primitive 0: NORMAL has a zero, NaN or infinite vector; all normals were recomputed",
                     "mesh 0 primitive 0: TEXCOORD_0 has 1 NaN or infinite values; set to 0"}));
        for (const Vertex& v : m->primitives[0].mesh.vertices)
            QCOMPARE(v.normal, glm::vec3(0, 0, 1));
        QCOMPARE(m->primitives[0].mesh.vertices[0].uv0, glm::vec2(0, 0)); // the whole pair is zeroed
    }

    void wrongJsonTypes()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["meshes"] = json::object({{"primitives", "not an array"}});
        std::string path = b.write(dir.path(), "types");
        QCOMPARE(loadError(path), path + ": not a valid glTF file: 'meshes' must be an array (it is an object)");
        b = quadModel();
        b.doc["meshes"][0]["primitives"] = "none";
        path = b.write(dir.path(), "types");
        QCOMPARE(loadError(path),
                 path + ": not a valid glTF file: meshes[0].primitives must be an array (it is a string)");
        b = quadModel();
        b.doc["nodes"][0] = 12;
        path = b.write(dir.path(), "types");
        QCOMPARE(loadError(path),
                 path + ": not a valid glTF file: nodes[0] must be an object (it is a number)");
        b = quadModel();
        b.doc["scene"] = "first";
        path = b.write(dir.path(), "types");
        QCOMPARE(loadError(path),
                 path + ": not a valid glTF file: 'scene' must be an integer (it is a string)");
        b = quadModel();
        b.doc["accessors"][0]["count"] = "four";
        path = b.write(dir.path(), "types", Container::Glb);
        QCOMPARE(loadError(path),
                 path + ": not a valid glTF file: 'count' property is not a positive integer.");

        b = quadModel();
        b.doc["nodes"][0]["translation"] = {1, 2}; // wrong length: ignored, never read past its end
        std::string error;
        const auto m = loadGltf(b.write(dir.path(), "types3"), {}, &error);
        QVERIFY2(m.has_value(), error.c_str());
        QCOMPARE(m->boundsMax, glm::vec3(1, 1, 0));
    }

    void absurdJsonNestingIsRefused()
    {
        test::TempDir dir;
        Builder b = quadModel();
        std::string path = b.write(dir.path(), "nest");
        const std::vector<std::uint8_t> bytes = readFile(path);
        std::string text(bytes.begin(), bytes.end());
        text.insert(text.size() - 1, ",\"extras\":" + std::string(100000, '[') + std::string(100000, ']'));
        writeFile(path, text.data(), text.size());
        QCOMPARE(loadError(path), path + ": not a valid glTF file: the JSON nests 100001 levels deep, more than the "
                                         "limit of 128");
    }

    void recursiveNodeGraphIsCut()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["nodes"][0]["children"] = {1};
        b.addNode({{"mesh", 0}, {"children", {0}}});
        QCOMPARE(loadWarnings(b.write(dir.path(), "cycle")),
                 (std::vector<std::string>{
                     "the node graph is recursive: node 0 is its own ancestor (through node 1); the cycle was cut"}));
        // A node that is its own child.
        b = quadModel();
        b.doc["nodes"][0]["children"] = {0};
        QCOMPARE(loadWarnings(b.write(dir.path(), "self")),
                 (std::vector<std::string>{
                     "the node graph is recursive: node 0 is its own ancestor (through node 0); the cycle was cut"}));
    }

    void sharedChildAndBadIndicesInTheGraph()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.addNode({{"children", {0}}});
        b.addNode({{"children", {0, 42}}, {"mesh", 7}});
        b.doc["scenes"][0]["nodes"] = {1, 2};
        size_t prims = 0;
        QCOMPARE(loadWarnings(b.write(dir.path(), "dag"), &prims),
                 (std::vector<std::string>{"node 2 names mesh 7, which does not exist; skipped",
                                           "node 0 has more than one parent (node 2 again); it is drawn once",
                                           "node 2 names node 42, which does not exist; skipped"}));
        QCOMPARE(prims, size_t(1));
    }

    void deepChainIsCut()
    {
        test::TempDir dir;
        Builder b = quadModel();
        for (int i = 1; i <= 300; ++i)
            b.addNode({{"children", {i - 1}}});
        b.doc["scenes"][0]["nodes"] = {300};
        const std::string path = b.write(dir.path(), "deep");
        QCOMPARE(loadError(path), path + ": nothing could be loaded: the node tree is deeper than 256 levels; "
                                         "nodes below were skipped");
    }

    void noScene()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc.erase("scenes");
        const std::string path = b.write(dir.path(), "noscene");
        QCOMPARE(loadError(path), path + ": it has no scene (the 'scenes' array is missing or empty)");
        b = quadModel();
        b.doc["scenes"][0]["nodes"] = json::array();
        QCOMPARE(loadError(b.write(dir.path(), "noscene")), path + ": the scene has nothing to draw");
    }

    void zeroSizeBuffer()
    {
        test::TempDir dir;
        Builder b = quadModel();
        std::string path = b.write(dir.path(), "zero");
        json doc = json::parse(readFile(path));
        doc["buffers"][0] = {{"byteLength", 0}, {"uri", "data:application/octet-stream;base64,"}};
        const std::string text = doc.dump();
        writeFile(path, text.data(), text.size());
        QCOMPARE(loadError(path), path + ": not a valid glTF file: Failed to decode 'uri' : "
                                         "data:application/octet-stream;base64, in Buffer");
    }

    void requiredAndUsedExtensions()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["extensionsUsed"] = {"KHR_materials_dispersion", "KHR_texture_transform", "EXT_meshopt_compression"};
        QCOMPARE(loadWarnings(b.write(dir.path(), "ext")),
                 (std::vector<std::string>{
                     "unsupported extensions, ignored: KHR_materials_dispersion, EXT_meshopt_compression"}));
        b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression", "KHR_texture_transform"};
        const std::string path = b.write(dir.path(), "ext");
        QCOMPARE(loadError(path),
                 path + ": it requires the unsupported extension KHR_draco_mesh_compression (extensionsRequired)");
    }

    void notGltfAtAll()
    {
        test::TempDir dir;
        const std::string text = writeText(dir, "text.gltf", "hello, this is not JSON");
        QCOMPARE(loadError(text), text + ": not a valid glTF file: [json.exception.parse_error.101] parse error at "
                                         "line 1, column 1: syntax error while parsing value - invalid literal; last "
                                         "read: 'h'");
        const std::string empty = writeText(dir, "empty.gltf", "");
        QCOMPARE(loadError(empty), empty + ": the file is empty");
        const std::string missing = dir.file("missing.glb");
        QCOMPARE(loadError(missing), missing + ": file not found");
        QCOMPARE(loadError(dir.path()), dir.path() + ": is a folder, not a file");
        const std::string glb = writeText(dir, "bad.glb", std::string("glTF\x02\0\0\0\xff\xff\0\0garbage", 19));
        QCOMPARE(loadError(glb), glb + ": not a valid glTF file: Too short data size for glTF Binary.");
        const std::string array = writeText(dir, "array.gltf", "[1, 2, 3]");
        QCOMPARE(loadError(array), array + ": not a valid glTF file: Root element is not a JSON object");
    }

    void missingPositionAndBadMode()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"NORMAL", 1}}}});
        b.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 9}});
        b.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", 1}}}, {"indices", 0}});
        QCOMPARE(loadWarnings(b.write(dir.path(), "prims")),
                 (std::vector<std::string>{
                     "mesh 0 ('Quad') primitive 1 was skipped: it has no POSITION attribute",
                     "mesh 0 ('Quad') primitive 2 was skipped: mode 9 is not a glTF primitive mode",
                     "mesh 0 ('Quad') primitive 3 was skipped: indices: accessor 0 (indices) is not a SCALAR of "
                     "unsigned byte, short or int"}));
    }

    void invalidMaterialAndTextureIndices()
    {
        test::TempDir dir;
        Builder b = quadModel();
        b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 3}}}}},
                            {"alphaMode", "SOMETIMES"}});
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        b.doc["meshes"][0]["primitives"].push_back(b.doc["meshes"][0]["primitives"][0]);
        b.doc["meshes"][0]["primitives"][1]["material"] = 5;
        std::string error;
        const auto m = loadGltf(b.write(dir.path(), "mat"), {}, &error);
        QVERIFY2(m.has_value(), error.c_str());
        QCOMPARE(m->warnings,
                 (std::vector<std::string>{
                     "the base colour texture of material 0 names texture 3, which does not exist; left out",
                     "material 0 has an invalid alphaMode 'SOMETIMES'; OPAQUE used",
                     "material 5 does not exist; the default material is used"}));
        QCOMPARE(m->primitives[1].material, -1);
    }
};

QTEST_GUILESS_MAIN(GltfBrokenTest)
#include "test_gltf_broken.moc"
