// The scene renderer's decisions in plain C++, without a GL context: what a frame draws
// (render/draw_list.h), which path it takes to its target (render/frame_path.h) and how each
// program is named (render/program_variant.h).
#include "geometry/primitives.h"
#include "render/draw_list.h"
#include "render/frame_path.h"
#include "render/frame_uniforms.h"
#include "render/program_variant.h"
#include "render/shadow_depth_variant.h"
#include "scene/camera.h"

#include "support/test_support.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <map>
#include <random>

using namespace lookbench;
using namespace lookbench::render;

namespace {
constexpr int kWidth = 640, kHeight = 480;

DrawSources previewSources()
{
    DrawSources s;
    s.sphere = meshBounds(makeUvSphere(1.0f, 64, 64));
    s.plane = meshBounds(makeGroundPlane(1, 1.0f));
    s.gizmo = meshBounds(makeUvSphere(1.0f, 16, 8));
    return s;
}

SceneDescription sphereOnly()
{
    SceneDescription scene;
    scene.objects.showSphere = true;
    scene.objects.showPlane = false;
    scene.light.enabled = false;
    scene.extraLights.clear();
    return scene;
}

DrawList build(const SceneDescription& scene, const DrawSources& sources, bool bounds = true)
{
    const FrameUniforms frame = makeFrameUniforms(scene, 1, kWidth, kHeight);
    DrawList list;
    list.culled.push_back(ShaderKey{}); // refilled, not appended to
    buildDrawList(scene, frame, kWidth, kHeight, sceneFeatures(scene, true), ShaderKey{}, sources, bounds, list);
    return list;
}

// Where a world point lands in pixels (bottom-left origin, as PixelRect).
glm::vec2 project(const SceneDescription& scene, const glm::vec3& p)
{
    const FrameUniforms f = makeFrameUniforms(scene, 1, kWidth, kHeight);
    const glm::vec4 clip = f.viewProjection * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return (ndc * 0.5f + 0.5f) * glm::vec2(kWidth, kHeight);
}

bool contains(const PixelRect& r, const glm::vec2& p)
{
    return p.x >= float(r.x0) && p.x <= float(r.x1) && p.y >= float(r.y0) && p.y <= float(r.y1);
}

// A model of small spheres, one instance per position, each with its own material index.
ModelData modelOfSpheres(const std::vector<glm::vec3>& positions, const std::vector<ModelMaterial>& materials)
{
    ModelData model;
    model.materials = materials;
    for (size_t i = 0; i < positions.size(); ++i) {
        ModelPrimitive p;
        p.mesh = makeUvSphere(0.25f, 8, 4);
        p.material = int(i % std::max<size_t>(materials.size(), 1));
        model.primitives.push_back(p);
        ModelInstance inst;
        inst.primitive = int(i);
        inst.world = glm::translate(glm::mat4(1.0f), positions[i]);
        model.instances.push_back(inst);
    }
    model.boundsMin = glm::vec3(-3.0f);
    model.boundsMax = glm::vec3(3.0f);
    return model;
}

void addModel(DrawSources& s, const ModelData& model, const std::vector<DrawMaterial>& materials)
{
    s.model = &model;
    for (const ModelPrimitive& p : model.primitives)
        s.primitives.push_back(meshBounds(p.mesh));
    s.modelMaterials = materials;
}
} // namespace

class DrawListTest : public QObject {
    Q_OBJECT
private slots:
    void sphereAndPlaneAreOpaqueDrawsWithTheSceneKey()
    {
        SceneDescription scene = sphereOnly();
        scene.objects.showPlane = true;
        scene.light.enabled = true;
        scene.light.position = glm::vec3(0.9f, 0.8f, 1.2f); // in view, beside the sphere
        scene.options.multiScatter = true;
        const DrawList list = build(scene, previewSources());
        QCOMPARE(int(list.opaque.size()), 2);
        QVERIFY(list.blended.empty());
        QVERIFY(list.culled.empty());
        QCOMPARE(list.opaque[0].mesh, DrawMesh::Sphere);
        QCOMPARE(list.opaque[1].mesh, DrawMesh::Plane);
        for (const DrawItem& d : list.opaque) {
            QVERIFY(d.editedMaterial);
            QVERIFY(d.cullBackFaces);
            QVERIFY(!d.frontFaceClockwise);
            QVERIFY(d.key.has(ShaderFeature::UseIbl));
            QVERIFY(d.key.has(ShaderFeature::UsePunctualLight));
            QVERIFY(d.key.has(ShaderFeature::UseMultiScatter));
        }
        QCOMPARE(list.shownKey.bits(), list.opaque[0].key.bits());
        // The plane's object matrix is its transform; its normal matrix keeps normals unit-length
        // under the non-uniform 3 x 1 x 3 scale (inverse transpose).
        const glm::vec4 corner = list.opaque[1].object.model * glm::vec4(1.0f, 0.0f, 1.0f, 1.0f);
        QVERIFY2(test::near(glm::vec3(corner), glm::vec3(3.0f, -1.0f, 3.0f), 1e-6f), test::str(glm::vec3(corner)));
        const glm::vec3 up = glm::mat3(list.opaque[1].object.normalMatrix) * glm::vec3(0, 1, 0);
        QVERIFY2(test::near(glm::normalize(up), glm::vec3(0, 1, 0), 1e-6f), test::str(up));
        // The light's marker is drawn at the light, and is in the coverage.
        QVERIFY(list.gizmo.has_value());
        QVERIFY2(test::near(glm::vec3(list.gizmo->model[3]), scene.light.position, 1e-6f),
                 test::str(glm::vec3(list.gizmo->model[3])));
        QVERIFY(contains(list.coverage, project(scene, scene.light.position)));
    }

    void coverageHoldsTheSphereAndNotTheCorners()
    {
        const SceneDescription scene = sphereOnly();
        const DrawList list = build(scene, previewSources());
        QVERIFY(!list.gizmo.has_value());
        QVERIFY(!list.coverage.empty());
        // The sphere's centre and its silhouette's extremes (radius 1 at the centre's depth, a lower
        // bound of the silhouette) are inside; the frame's corners are outside.
        const glm::vec3 right = glm::normalize(glm::cross(-cameraPosition(scene.camera), glm::vec3(0, 1, 0)));
        for (const glm::vec3& p : {glm::vec3(0.0f), right, -right, glm::vec3(0, 1, 0), glm::vec3(0, -1, 0)})
            QVERIFY2(contains(list.coverage, project(scene, p)), test::str(p));
        QVERIFY(!contains(list.coverage, {1.0f, 1.0f}));
        QVERIFY(!contains(list.coverage, {float(kWidth) - 1.0f, float(kHeight) - 1.0f}));
        QVERIFY(list.coverage.x0 >= 0 && list.coverage.y0 >= 0 && list.coverage.x1 <= kWidth &&
                list.coverage.y1 <= kHeight);
        // Without coverage bounds the whole viewport.
        QVERIFY(build(scene, previewSources(), false).coverage == (PixelRect{0, 0, kWidth, kHeight}));
    }

    void drawsBehindTheCameraAreCulledButKeepTheirKey()
    {
        SceneDescription scene = sphereOnly();
        scene.objects.sphereTransform.position = cameraPosition(scene.camera) * 3.0f; // behind the eye
        const DrawList list = build(scene, previewSources());
        QVERIFY(list.opaque.empty());
        QCOMPARE(int(list.culled.size()), 1);
        QVERIFY(list.culled[0].has(ShaderFeature::UseIbl));
        QVERIFY(list.coverage.empty());
    }

    void vertexTangentsFollowTheMesh()
    {
        DrawSources sources = previewSources();
        sources.sphere.hasTangents = false;
        QVERIFY(!build(sphereOnly(), sources).opaque[0].key.has(ShaderFeature::HasVertexTangents));
        sources.sphere.hasTangents = true;
        QVERIFY(build(sphereOnly(), sources).opaque[0].key.has(ShaderFeature::HasVertexTangents));
    }

    void modelMaterialsSortCullAndMirror()
    {
        ModelMaterial opaqueMat, maskMat, blendMat;
        maskMat.alphaMode = AlphaMode::Mask;
        blendMat.alphaMode = AlphaMode::Blend;
        blendMat.doubleSided = true;
        // Instance i uses material i % 3 (opaque, mask, blend); 3 is re-pointed at the blend
        // material and 4 at glTF's default one.
        ModelData model = modelOfSpheres({{0, 0, 0}, {0.5f, 0, 0}, {0, 0, -1.5f}, {0, 0, 1.5f}, {-0.5f, 0, 0}},
                                         {opaqueMat, maskMat, blendMat});
        model.primitives[3].material = 2; // blend, nearer the camera (at +Z) than instance 2
        model.primitives[4].material = -1; // glTF's default material
        model.instances[1].world = glm::scale(model.instances[1].world, glm::vec3(-1.0f, 1.0f, 1.0f));
        DrawSources sources = previewSources();
        ShaderKey normalMapped;
        normalMapped.set(ShaderFeature::HasNormalMap);
        addModel(sources, model,
                 {{normalMapped, AlphaMode::Opaque, false}, {ShaderKey{}, AlphaMode::Mask, false},
                  {ShaderKey{}, AlphaMode::Blend, true}});
        sources.defaultMaterial = {ShaderKey{}, AlphaMode::Opaque, false};
        SceneDescription scene = sphereOnly();
        scene.objects.showSphere = false;
        const DrawList list = build(scene, sources);

        QCOMPARE(int(list.opaque.size()), 3); // instances 0, 1 and 4
        QCOMPARE(int(list.blended.size()), 2);
        QCOMPARE(list.opaque[0].primitive, 0);
        QVERIFY(list.opaque[0].key.has(ShaderFeature::HasNormalMap));
        QVERIFY(!list.opaque[0].editedMaterial);
        QCOMPARE(list.opaque[1].primitive, 1);
        QVERIFY(list.opaque[1].key.has(ShaderFeature::AlphaMask));
        QVERIFY(list.opaque[1].frontFaceClockwise); // mirrored in x
        QVERIFY(!list.opaque[0].frontFaceClockwise);
        QCOMPARE(list.opaque[2].modelMaterial, -1);
        // Blended: back to front from the camera at +Z, double-sided without culling.
        QCOMPARE(list.blended[0].primitive, 2);
        QCOMPARE(list.blended[1].primitive, 3);
        for (const DrawItem& d : list.blended) {
            QVERIFY(d.key.has(ShaderFeature::AlphaBlend));
            QVERIFY(d.key.has(ShaderFeature::DoubleSided));
            QVERIFY(!d.cullBackFaces);
        }
        // Every instance casts, the blended ones too (through the depth pass's alpha test); only the
        // opaque ones get the plain depth program (render/shadow_depth_variant.h).
        QCOMPARE(int(list.shadowCasters.size()), 5);
        int alphaTested = 0;
        for (const DrawItem& d : list.shadowCasters)
            alphaTested += shadowDepthVariant(d.key) != 0 ? 1 : 0;
        QCOMPARE(alphaTested, 3); // the mask instance and the two blended ones
        QVERIFY(shadowDepthVariant(list.opaque[0].key) == 0);
        QVERIFY(shadowDepthVariant(list.opaque[1].key) & kShadowAlphaMask);
        QVERIFY(shadowDepthVariant(list.blended[0].key) & kShadowAlphaDither);
        // The edited material blended: the sphere draws its inside and outside, but casts once.
        ShaderKey blendKey;
        blendKey.set(ShaderFeature::AlphaBlend);
        SceneDescription blendedSphere = sphereOnly();
        DrawList blendedList;
        const FrameUniforms frame = makeFrameUniforms(blendedSphere, 1, kWidth, kHeight);
        buildDrawList(blendedSphere, frame, kWidth, kHeight, sceneFeatures(blendedSphere, true), blendKey, previewSources(),
                      true, blendedList);
        QCOMPARE(int(blendedList.blended.size()), 2);
        QCOMPARE(int(blendedList.shadowCasters.size()), 1);
        QVERIFY(!blendedList.shadowCasters[0].cullFrontFaces);
        // The edited material applied to the model: every instance opaque, with the edited key.
        scene.objects.applyMaterialToModel = true;
        const DrawList applied = build(scene, sources);
        QCOMPARE(int(applied.opaque.size()), 5);
        QVERIFY(applied.blended.empty());
        for (const DrawItem& d : applied.opaque) {
            QVERIFY(d.editedMaterial);
            QVERIFY(!d.key.has(ShaderFeature::HasNormalMap));
            QVERIFY(d.cullBackFaces);
        }
        // Hidden, nothing of it is drawn.
        scene.objects.showModel = false;
        QVERIFY(build(scene, sources).opaque.empty());
    }

    void framePathCases()
    {
        FramePathInputs in; // one fast pane, 1 sample, a plain target
        QCOMPARE(chooseFramePath(in, true), FramePath::DirectDisplay);
        QCOMPARE(chooseFramePath(in, false), FramePath::DisplayPass); // e.g. a float target
        FramePathInputs off = in;
        off.shortcutsAllowed = false;
        QCOMPARE(chooseFramePath(off, true), FramePath::DisplayPass);
        FramePathInputs msaa = in;
        msaa.samples = 4;
        QVERIFY(!wantsDirectDisplay(msaa));
        QCOMPARE(chooseFramePath(msaa, true), FramePath::DisplayResolve);
        msaa.onePane = false; // a comparison re-runs the display pass per pane
        QCOMPARE(chooseFramePath(msaa, true), FramePath::DisplayPass);
        FramePathInputs blend = in;
        blend.blending = true;
        QCOMPARE(chooseFramePath(blend, true), FramePath::DisplayPass);
        FramePathInputs ocio = in;
        ocio.displayFastPath = false;
        QCOMPARE(chooseFramePath(ocio, true), FramePath::DisplayPass);
        FramePathInputs resized = in;
        resized.targetIsFrameSized = false;
        QCOMPARE(chooseFramePath(resized, true), FramePath::DisplayPass);
        FramePathInputs reference = msaa;
        reference.onePane = true;
        reference.referenceIbl = true; // keeps the skybox in the samples: no sky resolve
        QVERIFY(!skyInResolve(reference.samples, reference.referenceIbl));
        QCOMPARE(chooseFramePath(reference, true), FramePath::DisplayPass);
        FramePathInputs hdr = in;
        hdr.showDisplay = false;
        QCOMPARE(chooseFramePath(hdr, true), FramePath::HdrOnly);
        FramePathInputs empty = in;
        empty.targetHasSize = false;
        QCOMPARE(chooseFramePath(empty, true), FramePath::HdrOnly);
    }

    void variantLayoutIsTheDocumentedOne()
    {
        ProgramVariant v;
        v.features.set(ShaderFeature::HasBaseColorMap);
        v.features.set(ShaderFeature::UsePunctualLight);
        v.extraPointLights = 2;
        v.referenceIbl = true;
        v.directDisplay = Tonemapper::AgX;
        const std::uint64_t k = v.packed();
        QCOMPARE(k & 0xffffffffu, std::uint64_t(v.features.normalised().bits()));
        QCOMPARE((k >> 32) & 3u, std::uint64_t(2));
        QCOMPARE((k >> 34) & 1u, std::uint64_t(1));
        QCOMPARE((k >> 36) & 15u, std::uint64_t(1 + int(Tonemapper::AgX)));
        QCOMPARE((k >> 40) & 7u, std::uint64_t(ProgramPass::Pbr));
        const ShaderDefines d = v.defines();
        QCOMPARE(QString::fromStdString(d.at("EXTRA_POINT_LIGHTS")), QString("2"));
        QVERIFY(d.count("REFERENCE_IBL") && d.count("DIRECT_DISPLAY") && d.count("TONEMAP_AGX"));
        QVERIFY(d.count("HAS_BASE_COLOR_MAP") && d.count("USE_PUNCTUAL_LIGHT"));
        // Without a punctual light the extra lights are not part of the program.
        v.features.set(ShaderFeature::UsePunctualLight, false);
        QVERIFY(!v.defines().count("EXTRA_POINT_LIGHTS"));
        QCOMPARE((v.packed() >> 32) & 3u, std::uint64_t(0));

        // The sampled specular lobe: bit 35 with the environment, never with the reference's estimator.
        ProgramVariant sampled;
        sampled.features.set(ShaderFeature::UseIbl);
        sampled.sampledSpecular = true;
        QCOMPARE((sampled.packed() >> 35) & 1u, std::uint64_t(1));
        QVERIFY(sampled.defines().count("SAMPLED_SPECULAR_IBL"));
        sampled.referenceIbl = true;
        QCOMPARE((sampled.packed() >> 35) & 1u, std::uint64_t(0));
        QVERIFY(!sampled.defines().count("SAMPLED_SPECULAR_IBL"));
        sampled.referenceIbl = false;
        sampled.features.set(ShaderFeature::MaterialIridescence); // keeps the split sum
        QCOMPARE((sampled.packed() >> 35) & 1u, std::uint64_t(0));
        sampled.features.set(ShaderFeature::MaterialIridescence, false);
        sampled.features.set(ShaderFeature::UseIbl, false);
        QCOMPARE((sampled.packed() >> 35) & 1u, std::uint64_t(0));

        ProgramVariant sky;
        sky.pass = ProgramPass::SkyResolve;
        sky.features.set(ShaderFeature::UseIbl);
        sky.features.set(ShaderFeature::HasNormalMap); // not read by a sky pass: dropped
        sky.background = BackgroundMode::SolidColor;
        sky.resolveSamples = 8;
        sky.referenceIbl = true; // PBR only: dropped
        const std::uint64_t s = sky.packed();
        QCOMPARE(s & 0xffffffffu, std::uint64_t(ShaderFeature::UseIbl));
        QCOMPARE((s >> 34) & 1u, std::uint64_t(0));
        QCOMPARE((s >> 40) & 7u, std::uint64_t(ProgramPass::SkyResolve));
        QCOMPARE((s >> 43) & 3u, std::uint64_t(BackgroundMode::SolidColor));
        QCOMPARE((s >> 45) & 15u, std::uint64_t(8));
        const ShaderDefines sd = sky.defines();
        QVERIFY(sd.count("SKY_COLOUR") && sd.count("USE_IBL") && !sd.count("HAS_NORMAL_MAP"));
        QCOMPARE(QString::fromStdString(sd.at("RESOLVE_SAMPLES")), QString("8"));
    }

    // One key per program: over random variants, equal keys always mean equal stages and defines,
    // and different stages or defines always mean different keys.
    void equalKeysAreEqualPrograms()
    {
        std::mt19937 rng(17);
        std::map<std::uint64_t, std::pair<std::vector<std::string>, ShaderDefines>> byKey;
        std::map<std::pair<std::vector<std::string>, ShaderDefines>, std::uint64_t> byProgram;
        const auto paths = [](const ProgramVariant& v) {
            std::vector<std::string> p;
            for (const ShaderStage& s : v.stages())
                p.push_back(s.path);
            return p;
        };
        for (int i = 0; i < 20000; ++i) {
            ProgramVariant v;
            v.pass = ProgramPass(rng() % kProgramPassCount);
            // 64-bit shift: with bit 31 in use the features fill all 32 bits.
            v.features = ShaderKey::fromBits(std::uint32_t(rng()) &
                                             std::uint32_t((std::uint64_t(1) << kShaderFeatureBits) - 1u));
            v.extraPointLights = int(rng() % 4);
            v.referenceIbl = rng() % 2;
            v.sampledSpecular = rng() % 2;
            if (rng() % 2)
                v.directDisplay = Tonemapper(rng() % (1 + int(Tonemapper::Hable)));
            v.background = BackgroundMode(rng() % 3);
            v.resolveSamples = int(rng() % 9);
            const auto program = std::pair{paths(v), v.defines()};
            const std::uint64_t key = v.packed();
            const auto [k, newKey] = byKey.emplace(key, program);
            // The skybox from the cube or from its faces outside the environment mode, and the
            // resolve of 0 samples and the sky alone, are one program under two keys (the shader
            // library builds it once): allowed. One key for two programs never is.
            QVERIFY2(k->second == program, qPrintable(QString::number(key, 16)));
            const auto [p, newProgram] = byProgram.emplace(program, key);
            if (p->second != key)
                QVERIFY(v.pass != ProgramPass::Pbr && v.pass != ProgramPass::Gizmo);
        }
    }
};

QTEST_GUILESS_MAIN(DrawListTest)
#include "test_draw_list.moc"
