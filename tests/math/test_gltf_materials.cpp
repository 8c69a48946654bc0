// glTF materials mapped to ours: factors, sRGB flags, metallicRoughness + occlusion kept as two
// bindings (one shared image detected, never combined), KHR_texture_transform, emissive strength, texCoord sets, samplers, alpha.
#include "gltf/gltf_loader.h"
#include "support/test_support.h"
#include "test_gltf_fixtures.h"

#include <glm/gtc/constants.hpp>

#include <QTest>

using namespace lookbench;
using lookbench::test::near;
using namespace gltftest;

namespace {

ModelData loadOk(const std::string& path)
{
    std::string error;
    auto model = loadGltf(path, {}, &error);
    if (!model)
        qFatal("unexpected load failure: %s", error.c_str());
    return std::move(*model);
}

// The quad with material 0 and the given JSON for it; images are PNGs written beside the file.
Builder withMaterial(json material)
{
    Builder b = quadModel();
    b.add("materials", std::move(material));
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    return b;
}


} // namespace

class GltfMaterialsTest : public QObject {
    Q_OBJECT
private slots:
    void factorsAndFlags()
    {
        test::TempDir dir;
        Builder b = withMaterial({{"name", "Paint"},
                                  {"pbrMetallicRoughness",
                                   {{"baseColorFactor", {0.5, 0.25, 1.0, 0.75}}, {"metallicFactor", 0.3}, {"roughnessFactor", 0.6}}},
                                  {"emissiveFactor", {1.0, 0.5, 0.0}},
                                  {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}},
                                                  {"KHR_materials_ior", {{"ior", 1.33}}}}},
                                  {"alphaMode", "MASK"},
                                  {"alphaCutoff", 0.3},
                                  {"doubleSided", true}});
        b.add("materials", json::object()); // every default
        b.doc["meshes"][0]["primitives"].push_back(b.doc["meshes"][0]["primitives"][0]);
        b.doc["meshes"][0]["primitives"][1]["material"] = 1;
        const ModelData m = loadOk(b.write(dir.path(), "factors"));
        QVERIFY(m.warnings.empty());
        QCOMPARE(m.materials.size(), size_t(2));
        const ModelMaterial& p = m.materials[0];
        QCOMPARE(p.material.name, std::string("Paint"));
        QCOMPARE(p.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
        QCOMPARE(p.material.baseColor, glm::vec3(0.5f, 0.25f, 1.0f));
        QCOMPARE(p.material.metallic, 0.3f);
        QCOMPARE(p.material.roughness, 0.6f);
        QCOMPARE(p.material.emissiveColor, glm::vec3(1.0f, 0.5f, 0.0f));
        QCOMPARE(p.material.emissiveStrength, 4.0f);
        QCOMPARE(p.material.ior, 1.33f);
        QCOMPARE(p.alphaMode, AlphaMode::Mask);
        QCOMPARE(p.alphaCutoff, 0.3f);
        QVERIFY(p.doubleSided);
        const ModelMaterial& d = m.materials[1];
        QCOMPARE(d.material.baseColor, glm::vec3(1.0f)); // glTF defaults, not ours
        QCOMPARE(d.material.metallic, 1.0f);
        QCOMPARE(d.material.roughness, 1.0f);
        QCOMPARE(d.material.emissiveColor, glm::vec3(0.0f));
        QCOMPARE(d.material.emissiveStrength, 1.0f);
        QCOMPARE(d.alphaMode, AlphaMode::Opaque);
        QCOMPARE(d.alphaCutoff, 0.5f);
        QVERIFY(!d.doubleSided);
    }

    void texturesKeepPixelsAndColourSpace()
    {
        test::TempDir dir;
        writePng(dir.file("c.png"), 2, 1, {200, 100, 50, 128, 0, 255, 10, 255});
        Builder b = withMaterial({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                                  {"normalTexture", {{"index", 1}, {"scale", 0.7}}},
                                  {"emissiveTexture", {{"index", 0}}},
                                  {"occlusionTexture", {{"index", 1}, {"strength", 0.4}}}});
        b.add("images", {{"uri", "c.png"}});
        b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 33071}, {"wrapT", 33648}});
        b.add("textures", {{"source", 0}});
        b.add("textures", {{"source", 0}, {"sampler", 0}});
        const ModelData m = loadOk(b.write(dir.path(), "tex"));
        QVERIFY(m.warnings.empty());
        const ModelMaterial& mat = m.materials[0];
        const ModelTexture& base = m.textures[size_t(mat.baseColor.texture)];
        QVERIFY(base.srgb);
        QCOMPARE(base.image->width, 2);
        QCOMPARE(base.image->bytesPerChannel, 1);
        // Straight alpha survives decoding (no premultiplication).
        QCOMPARE(base.image->pixels, (std::vector<std::uint8_t>{200, 100, 50, 128, 0, 255, 10, 255}));
        QCOMPARE(mat.emissive.texture, mat.baseColor.texture); // same texture, same colour space: shared
        const ModelTexture& normal = m.textures[size_t(mat.normal.texture)];
        QVERIFY(!normal.srgb);
        QVERIFY(normal.image == base.image); // one image decoded once
        QCOMPARE(normal.wrapS, 33071);
        QCOMPARE(normal.wrapT, 33648);
        QCOMPARE(normal.minFilter, 9728);
        QCOMPARE(normal.magFilter, 9728);
        QVERIFY(!normal.mipmaps);
        QCOMPARE(base.wrapS, 10497); // no sampler: REPEAT, LINEAR_MIPMAP_LINEAR / LINEAR
        QCOMPARE(base.minFilter, 9987);
        QCOMPARE(base.magFilter, 9729);
        QVERIFY(base.mipmaps);
        QCOMPARE(mat.material.normalStrength, 0.7f);
        QCOMPARE(mat.material.aoStrength, 0.4f);
        QVERIFY(mat.occlusion.texture >= 0 && mat.metallicRoughness.texture < 0 && !mat.ormSharedImage);
    }

    void ormSharedImageIsNotCopied()
    {
        test::TempDir dir;
        writePng(dir.file("orm.png"), 1, 1, {10, 20, 30, 255});
        Builder b = withMaterial({{"pbrMetallicRoughness", {{"metallicRoughnessTexture", {{"index", 0}}}}},
                                  {"occlusionTexture", {{"index", 1}}}});
        b.add("images", {{"uri", "orm.png"}});
        b.add("textures", {{"source", 0}});
        b.add("textures", {{"source", 0}}); // a second texture object naming the same image
        const ModelData m = loadOk(b.write(dir.path(), "orm"));
        const ModelMaterial& mat = m.materials[0];
        QVERIFY(mat.ormSharedImage);
        QCOMPARE(m.textures.size(), size_t(2));
        QVERIFY(m.textures[0].image == m.textures[1].image);
        QCOMPARE(mat.metallicRoughness.texture, 0);
        QCOMPARE(mat.occlusion.texture, 1);
    }

    // Separate images stay separate: the renderer samples each at its own UVs, so nothing is combined
    // (and no third image is made).
    void ormFromSeparateImagesStaysSeparate()
    {
        test::TempDir dir;
        writePng(dir.file("mr.png"), 2, 1, {1, 2, 3, 255, 4, 5, 6, 255});
        writePng(dir.file("ao.png"), 1, 1, {77, 0, 0, 255});
        Builder b = withMaterial({{"pbrMetallicRoughness", {{"metallicRoughnessTexture", {{"index", 0}}}}},
                                  {"occlusionTexture", {{"index", 1}}}});
        b.add("images", {{"uri", "mr.png"}});
        b.add("images", {{"uri", "ao.png"}});
        b.add("textures", {{"source", 0}});
        b.add("textures", {{"source", 1}});
        const ModelData m = loadOk(b.write(dir.path(), "orm2"));
        const ModelMaterial& mat = m.materials[0];
        QVERIFY(!mat.ormSharedImage);
        QCOMPARE(m.textures.size(), size_t(2));
        QCOMPARE(m.textures[size_t(mat.metallicRoughness.texture)].image->width, 2);
        QCOMPARE(m.textures[size_t(mat.occlusion.texture)].image->pixels, (std::vector<std::uint8_t>{77, 0, 0, 255}));
        QVERIFY(!m.textures[size_t(mat.occlusion.texture)].srgb);
    }

    void metallicRoughnessAloneHasNoOcclusion()
    {
        test::TempDir dir;
        writePng(dir.file("mr.png"), 1, 1, {255, 128, 64, 255});
        Builder b = withMaterial({{"pbrMetallicRoughness", {{"metallicRoughnessTexture", {{"index", 0}}}}}});
        b.add("images", {{"uri", "mr.png"}});
        b.add("textures", {{"source", 0}});
        const ModelMaterial mat = loadOk(b.write(dir.path(), "mr")).materials[0];
        QVERIFY(mat.occlusion.texture < 0 && !mat.ormSharedImage);
        QCOMPARE(mat.metallicRoughness.texture, 0);
    }

    void textureTransformAndTexCoordSets()
    {
        test::TempDir dir;
        writePng(dir.file("c.png"), 1, 1, {1, 2, 3, 4});
        Builder b = withMaterial(
            {{"pbrMetallicRoughness",
              {{"baseColorTexture",
                {{"index", 0},
                 {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"rotation", glm::half_pi<double>()},
                                                             {"scale", {2, 3}}, {"texCoord", 1}}}}}}}}},
             {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}}});
        b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] =
            b.addFloats({0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f}, "VEC2", 2);
        b.add("images", {{"uri", "c.png"}});
        b.add("textures", {{"source", 0}});
        b.doc["extensionsUsed"] = {"KHR_texture_transform"};
        const ModelData m = loadOk(b.write(dir.path(), "xf"));
        QVERIFY(m.warnings.empty());
        const ModelMaterial& mat = m.materials[0];
        QCOMPARE(mat.baseColor.texCoord, 1); // the extension's texCoord overrides
        QCOMPARE(mat.emissive.texCoord, 1);
        QCOMPARE(mat.emissive.uvTransform, glm::mat3(1.0f));
        // uv (1, 0): scale -> (2, 0); rotate by the extension's [cos sin; -sin cos] at 90 deg -> (0, -2);
        // offset -> (0.5, -1.75).
        const glm::vec3 uv = mat.baseColor.uvTransform * glm::vec3(1, 0, 1);
        QVERIFY2(near(uv.x, 0.5f) && near(uv.y, -1.75f), qPrintable(QString("%1 %2").arg(uv.x).arg(uv.y)));
        const MeshData& mesh = m.primitives[0].mesh;
        QVERIFY(mesh.hasUv1);
        QCOMPARE(mesh.vertices[3].uv1, glm::vec2(0.7f, 0.8f));
    }

    void blendAndUnsupportedMaterialExtensions()
    {
        test::TempDir dir;
        Builder b = withMaterial({{"alphaMode", "BLEND"},
                                  {"extensions", {{"KHR_materials_dispersion", {{"dispersion", 0.5}}}}}});
        b.doc["extensionsUsed"] = {"KHR_materials_dispersion"};
        const ModelData m = loadOk(b.write(dir.path(), "cc"));
        QCOMPARE(m.materials[0].alphaMode, AlphaMode::Blend);
        QCOMPARE(m.warnings, (std::vector<std::string>{
                                 "unsupported extensions, ignored: KHR_materials_dispersion",
                                 "material 0 uses the unsupported extension KHR_materials_dispersion; ignored"}));
    }

    void embeddedAndBufferViewImages()
    {
        test::TempDir dir;
        writePng(dir.file("c.png"), 1, 1, {9, 8, 7, 6});
        const std::vector<std::uint8_t> png = readFile(dir.file("c.png"));
        for (const bool inBuffer : {false, true}) {
            Builder b = withMaterial({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
            if (inBuffer)
                b.add("images", {{"bufferView", b.addView(png.data(), png.size())}, {"mimeType", "image/png"}});
            else
                b.add("images", {{"uri", "data:image/png;base64," + base64(png)}});
            b.add("textures", {{"source", 0}});
            const ModelData m = loadOk(b.write(dir.path(), "emb", inBuffer ? Container::Glb : Container::Embedded));
            QVERIFY(m.warnings.empty());
            QCOMPARE(m.textures[0].image->pixels, (std::vector<std::uint8_t>{9, 8, 7, 6}));
        }
    }
};

QTEST_GUILESS_MAIN(GltfMaterialsTest)
#include "test_gltf_materials.moc"
