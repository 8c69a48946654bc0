// glTF models in the scene renderer, from ModelData built in code: the model's own materials with
// their alpha modes (mask cutoff, premultiplied blend), double-sidedness, and the edited material
// applied instead. Values are read back from the HDR result against exact expectations.
#include "gltf/model_data.h"
#include "scene/camera.h"
#include "support/headless_renderer.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QTest>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
// Half-float storage of values up to 1: 2^-11 relative, plus one rounding of the blend.
constexpr float kTol = 2e-3f;
const glm::vec3 kBackground(0.0f, 0.0f, 1.0f);

SceneDescription modelScene()
{
    SceneDescription s = bareScene();
    s.objects.showSphere = false;
    s.objects.showModel = true;
    s.environment.background = BackgroundMode::SolidColor;
    s.environment.backgroundColor = kBackground;
    return s;
}

glm::vec3 centreWith(std::shared_ptr<ModelData> model, const SceneDescription& scene)
{
    HeadlessRenderer gpu;
    gpu.renderer.setModel(std::move(model));
    return gpu.renderHdr(scene, kSize, kSize).centre();
}

} // namespace

class SceneModelTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void opaqueModelShowsItsOwnMaterial()
    {
        const glm::vec3 c = centreWith(quadModel(AlphaMode::Opaque, 1.0f, false), modelScene());
        QVERIFY2(near(c, glm::vec3(1.0f), kTol), str(c)); // emissive 1, nothing else lights it
    }

    void maskDiscardsBelowTheCutoff()
    {
        glm::vec3 c = centreWith(quadModel(AlphaMode::Mask, 0.3f, false), modelScene());
        QVERIFY2(near(c, kBackground, kTol), str(c));
        c = centreWith(quadModel(AlphaMode::Mask, 0.7f, false), modelScene());
        QVERIFY2(near(c, glm::vec3(1.0f), kTol), str(c));
    }

    void blendIsPremultipliedOver()
    {
        // out = alpha * emissive + (1 - alpha) * background.
        const glm::vec3 c = centreWith(quadModel(AlphaMode::Blend, 0.25f, false), modelScene());
        QVERIFY2(near(c, 0.25f * glm::vec3(1.0f) + 0.75f * kBackground, kTol), str(c));
    }

    void backFacesNeedDoubleSided()
    {
        glm::vec3 c = centreWith(quadModel(AlphaMode::Opaque, 1.0f, false, true), modelScene());
        QVERIFY2(near(c, kBackground, kTol), str(c));
        c = centreWith(quadModel(AlphaMode::Opaque, 1.0f, true, true), modelScene());
        QVERIFY2(near(c, glm::vec3(1.0f), kTol), str(c));
    }

    void editedMaterialCanReplaceTheModels()
    {
        SceneDescription scene = modelScene();
        scene.objects.applyMaterialToModel = true;
        scene.material.baseColor = glm::vec3(0.0f);
        scene.material.emissiveColor = glm::vec3(0.0f, 0.5f, 0.0f);
        const glm::vec3 c = centreWith(quadModel(AlphaMode::Blend, 0.25f, false), scene);
        QVERIFY2(near(c, glm::vec3(0.0f, 0.5f, 0.0f), kTol), str(c)); // opaque: the edited material has no alpha
    }

    void derivativeTangentFrameMatchesVertexTangents()
    {
        // A normal map tilted toward +u on a lit quad: the frame built from screen-space derivatives
        // (primitive without tangents) must shade like the vertex tangents of the same flat quad.
        const auto litQuad = [](bool withTangents) {
            auto m = quadModel(AlphaMode::Opaque, 1.0f, false);
            ModelMaterial& mat = m->materials[0];
            mat.material.emissiveColor = glm::vec3(0.0f);
            mat.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
            mat.material.roughness = 0.8f;
            auto image = std::make_shared<ModelImage>();
            image->width = image->height = 4;
            image->pixels.assign(4 * 4 * 4, 0);
            for (size_t i = 0; i < 16; ++i) {
                image->pixels[i * 4 + 0] = 204; // x = +0.6: toward +u (+X on this quad)
                image->pixels[i * 4 + 1] = 128;
                image->pixels[i * 4 + 2] = 230;
                image->pixels[i * 4 + 3] = 255;
            }
            ModelTexture tex;
            tex.image = image;
            m->textures.push_back(tex);
            mat.normal.texture = 0;
            m->primitives[0].mesh.hasTangents = withTangents;
            return m;
        };
        SceneDescription scene = modelScene();
        scene.light.enabled = true;
        scene.light.position = glm::vec3(3.0f, 0.0f, 1.0f);
        HeadlessRenderer gpu;
        gpu.renderer.setModel(litQuad(true));
        const HdrFrame vertex = gpu.renderHdr(scene, kSize, kSize);
        gpu.renderer.setModel(litQuad(false));
        const HdrFrame derived = gpu.renderHdr(scene, kSize, kSize);
        gpu.renderer.setModel(nullptr);
        scene.light.position = glm::vec3(-3.0f, 0.0f, 1.0f);
        gpu.renderer.setModel(litQuad(false));
        const HdrFrame otherSide = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY(gpu.shaders.anyProgramDefines("HAS_NORMAL_MAP") && gpu.shaders.anyProgramDefines("HAS_VERTEX_TANGENTS"));
        const glm::vec3 a = vertex.centre(), b = derived.centre(), c = otherSide.centre();
        // Derivatives of a flat quad are exact up to fp32 rounding: 1e-3 relative is generous.
        QVERIFY2(near(a, b, kTol) || glm::length(a - b) < 1e-3f * glm::length(a), str(a) + " vs " + str(b));
        QVERIFY2(luminance(b) > 1.5f * luminance(c), str(b) + " vs " + str(c)); // tilt is toward +X
    }

    void drawsOutsideTheFrustumAreCulledWithoutChangingTheImage()
    {
        // The emissive quad in the middle, a copy across the right edge of the view (half of it
        // visible), one far to the right and one behind the camera. Only the last two may be culled,
        // and culling them must leave every pixel as it was without them.
        SceneDescription scene = modelScene();
        scene.camera.distance = 6.0f; // the view is 4.4 wide at the quad: room for a gap beside it
        const float halfWidth = scene.camera.distance * std::tan(glm::radians(0.5f * scene.camera.fovYDegrees));
        const auto withCopies = [&](std::vector<glm::vec3> offsets) {
            auto m = quadModel(AlphaMode::Opaque, 1.0f, false);
            const glm::mat4 base = m->instances[0].world;
            for (const glm::vec3& o : offsets) {
                ModelInstance inst = m->instances[0];
                inst.world = glm::translate(glm::mat4(1.0f), o) * base;
                m->instances.push_back(inst);
            }
            return m;
        };
        // The copy across the edge spans x from halfWidth - 0.5 to halfWidth + 1.5.
        const glm::vec3 eye = cameraPosition(scene.camera);
        const glm::vec3 acrossEdge(halfWidth + 0.5f, 0.0f, 0.0f), farRight(20.0f * halfWidth, 0.0f, 0.0f),
            behindEye = 2.0f * (eye - scene.camera.target);

        HeadlessRenderer gpu;
        gpu.renderer.setModel(withCopies({acrossEdge, farRight, behindEye}));
        const HdrFrame all = gpu.renderHdr(scene, kSize, kSize);
        QCOMPARE(gpu.renderer.lastFrame().culledDraws, 2);
        gpu.renderer.setModel(withCopies({acrossEdge}));
        const HdrFrame visibleOnly = gpu.renderHdr(scene, kSize, kSize);
        QCOMPARE(gpu.renderer.lastFrame().culledDraws, 0);
        QVERIFY(all.rgb == visibleOnly.rgb);
        // The copy across the edge was drawn: the right-most column is lit, and the gap between the
        // two quads (x from 1 to halfWidth - 0.5) shows the background.
        QVERIFY2(near(all.at(kSize - 1, kSize / 2), glm::vec3(1.0f), kTol), str(all.at(kSize - 1, kSize / 2)));
        const float gapX = 0.5f * (1.0f + halfWidth - 0.5f);
        const int gapColumn = int(std::lround((0.5f + 0.5f * gapX / halfWidth) * kSize));
        QVERIFY2(near(all.at(gapColumn, kSize / 2), kBackground, kTol), str(all.at(gapColumn, kSize / 2)));
    }

    void hidingTheModelShowsTheBackground()
    {
        SceneDescription scene = modelScene();
        scene.objects.showModel = false;
        const glm::vec3 c = centreWith(quadModel(AlphaMode::Opaque, 1.0f, false), scene);
        QVERIFY2(near(c, kBackground, kTol), str(c));
    }
};

QTEST_GUILESS_MAIN(SceneModelTest)
#include "test_scene_model.moc"
