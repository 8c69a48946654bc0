// Opacity of the edited material (docs/opacity.md): alpha modes on the preview sphere and the ground,
// with pixels read back over a known background, and the draw list that sorts them (inside of the
// sphere first, then its outside, by distance with the rest of the blended draws).
#include "geometry/primitives.h"
#include "render/draw_list.h"
#include "render/frame_uniforms.h"
#include "render/material_gpu.h"
#include "support/headless_renderer.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 48;
// RGBA16F rounding of values below 1 (2^-11 relative) after one or two blends: 2e-3 is ~4 steps.
constexpr float kBlendTolerance = 2e-3f;
const glm::vec3 kBackground(0.2f, 0.4f, 0.8f);

// No environment, no light: the sphere shows its emission alone (white, base black), over a solid
// background, so every pixel is an exact mix of the two.
SceneDescription emissiveScene(AlphaMode mode, float opacity)
{
    SceneDescription scene = bareScene();
    scene.environment.background = BackgroundMode::SolidColor;
    scene.environment.backgroundColor = kBackground;
    scene.options.msaaSamples = 1; // the skybox behind the draws (blendIsTheMixWithMultisampling: the resolve)
    Material& m = scene.material;
    m.baseColor = glm::vec3(0.0f);
    m.emissiveColor = glm::vec3(1.0f);
    m.alphaMode = mode;
    m.opacity = opacity;
    return scene;
}

float worstError(const HdrFrame& f, const glm::vec3& expected, float discRadius)
{
    float worst = 0.0f;
    const float r = discRadius * 0.25f * float(f.width);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const float dx = float(x) + 0.5f - 0.5f * float(f.width), dy = float(y) + 0.5f - 0.5f * float(f.height);
            if (dx * dx + dy * dy <= r * r)
                worst = std::max(worst, glm::length(f.at(x, y) - expected));
        }
    return worst;
}

render::DrawSources previewSources()
{
    render::DrawSources s;
    s.sphere = meshBounds(makeUvSphere(1.0f, 64, 64));
    s.plane = meshBounds(makeGroundPlane(1, 1.0f));
    s.gizmo = meshBounds(makeUvSphere(1.0f, 16, 8));
    return s;
}
} // namespace

class MaterialOpacityTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // Blend at opacity a over the background: the sphere's inside then its outside, each
    // premultiplied, give bg (1 - a)^2 + E (1 - (1 - a)^2); the plane alone, one layer, the plain mix.
    void blendIsTheMixOverTheBackground()
    {
        HeadlessRenderer gpu;
        const float a = 0.5f;
        SceneDescription scene = emissiveScene(AlphaMode::Blend, a);
        const HdrFrame sphere = gpu.renderHdr(scene, kSize, kSize);
        const glm::vec3 twoLayers = kBackground * (1.0f - a) * (1.0f - a) + glm::vec3(1.0f) * (1.0f - (1.0f - a) * (1.0f - a));
        const float sphereError = worstError(sphere, twoLayers, 0.9f);
        QVERIFY2(gpu.renderer.lastFrame().shaderKey.find("ALPHA_BLEND") != std::string::npos,
                 gpu.renderer.lastFrame().shaderKey.c_str());
        // Outside the sphere the background is untouched.
        QVERIFY(glm::length(sphere.at(1, 1) - kBackground) < kBlendTolerance);

        scene.objects.showSphere = false;
        scene.objects.showPlane = true;
        scene.objects.planeTransform = Transform{glm::vec3(0.0f), glm::vec3(90.0f, 0.0f, 0.0f), glm::vec3(3.0f)};
        const HdrFrame plane = gpu.renderHdr(scene, kSize, kSize);
        const float planeError = worstError(plane, glm::mix(kBackground, glm::vec3(1.0f), a), 0.9f);
        qInfo("blend at %.2f: sphere (two layers) worst %.2e, plane (one layer) worst %.2e, tolerance %.0e", double(a),
              double(sphereError), double(planeError), double(kBlendTolerance));
        QVERIFY2(sphereError <= kBlendTolerance, qPrintable(QString::number(sphereError)));
        QVERIFY2(planeError <= kBlendTolerance, qPrintable(QString::number(planeError)));
    }

    // The same through the multisampled path, where the sky is composited in the resolve.
    void blendIsTheMixWithMultisampling()
    {
        HeadlessRenderer gpu;
        SceneDescription scene = emissiveScene(AlphaMode::Blend, 0.25f);
        scene.options.msaaSamples = 4;
        const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
        const float b = 0.75f * 0.75f;
        const float error = worstError(f, kBackground * b + glm::vec3(1.0f - b), 0.85f);
        qInfo("blend at 0.25 with 4x MSAA: worst %.2e", double(error));
        QVERIFY2(error <= kBlendTolerance, qPrintable(QString::number(error)));
    }

    // Mask: below the cutoff the surface is discarded (the background shows), at or above it opaque.
    void maskDiscardsBelowTheCutoff()
    {
        HeadlessRenderer gpu;
        SceneDescription scene = emissiveScene(AlphaMode::Mask, 0.4f);
        scene.material.alphaCutoff = 0.5f;
        const HdrFrame below = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY2(gpu.renderer.lastFrame().shaderKey.find("ALPHA_MASK") != std::string::npos,
                 gpu.renderer.lastFrame().shaderKey.c_str());
        QCOMPARE(worstError(below, kBackground, 1.0f) <= kBlendTolerance, true);
        scene.material.opacity = 0.6f;
        const HdrFrame above = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY(worstError(above, glm::vec3(1.0f), 0.9f) <= kBlendTolerance);
        scene.material.alphaCutoff = 0.7f;
        QVERIFY(worstError(gpu.renderHdr(scene, kSize, kSize), kBackground, 1.0f) <= kBlendTolerance);
    }

    // Opaque ignores the opacity: the key and the pixels are the ones of an opaque material.
    void opaqueIgnoresOpacity()
    {
        HeadlessRenderer gpu;
        SceneDescription scene = emissiveScene(AlphaMode::Opaque, 0.1f);
        const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY(worstError(f, glm::vec3(1.0f), 0.9f) <= kBlendTolerance);
        Material plain;
        Material faint = plain;
        faint.opacity = 0.1f;
        faint.alphaCutoff = 0.9f;
        QCOMPARE(render::materialKey(ShaderKey{}, faint, {}).bits(), render::materialKey(ShaderKey{}, plain, {}).bits());
    }

    // The draw list: a blending sphere is two draws in the blended pass, its inside (front faces
    // culled, normals flipped) before its outside; with the ground blending too the far one goes first.
    void blendedDrawsAreSortedFarToNear()
    {
        SceneDescription scene = emissiveScene(AlphaMode::Blend, 0.5f);
        scene.objects.showPlane = true;
        const render::DrawSources sources = previewSources();
        const render::FrameUniforms frame = render::makeFrameUniforms(scene, 1, kSize * 10, kSize * 10);
        const ShaderKey edited = render::materialKey(ShaderKey{}, scene.material, {});
        render::DrawList list;
        render::buildDrawList(scene, frame, kSize * 10, kSize * 10, render::sceneFeatures(scene, false), edited, sources, true, list);
        QVERIFY(list.opaque.empty());
        QCOMPARE(list.blended.size(), size_t(3));
        for (size_t i = 1; i < list.blended.size(); ++i)
            QVERIFY(list.blended[i - 1].blendDistance >= list.blended[i].blendDistance);
        std::vector<const render::DrawItem*> spheres;
        for (const render::DrawItem& d : list.blended)
            if (d.mesh == render::DrawMesh::Sphere)
                spheres.push_back(&d);
        QCOMPARE(spheres.size(), size_t(2));
        QVERIFY(spheres[0]->cullFrontFaces && spheres[0]->key.has(ShaderFeature::DoubleSided));
        QVERIFY(!spheres[1]->cullFrontFaces && spheres[1]->cullBackFaces);
        QVERIFY(list.shownKey.has(ShaderFeature::AlphaBlend));

        scene.material.alphaMode = AlphaMode::Mask;
        render::buildDrawList(scene, frame, kSize * 10, kSize * 10, render::sceneFeatures(scene, false),
                              render::materialKey(ShaderKey{}, scene.material, {}), sources, true, list);
        QVERIFY(list.blended.empty());
        QCOMPARE(list.opaque.size(), size_t(2));
    }
};

QTEST_GUILESS_MAIN(MaterialOpacityTest)
#include "test_material_opacity.moc"
