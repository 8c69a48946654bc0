// The point light's shadow map keeps its own texture units when the material binds every map: a
// clearcoat normal map (unit 12) once shared its unit with the shadow's raw depth, so the PCSS blocker
// search read the coat's normals as depth on the ground in the coat material. With the coat map bound,
// ground pixels whose segment to the light crosses the sphere stay dark and the others lit, as without.
#include "render/aov_image.h"
#include "render/ray_scene.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>
#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

class ShadowTextureUnitsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void coatNormalMapLeavesTheShadowAlone()
    {
        constexpr int kSize = 80;
        constexpr float kRadius = 0.5f;
        const glm::vec3 light(0.7f, 2.5f, 0.4f), centre(0.0f, 0.8f, 0.0f);
        TempDir dir;
        const std::string flat = dir.file("flat.png");
        std::vector<float> px(16 * 16 * 3);
        for (size_t i = 0; i < px.size(); i += 3) {
            px[i] = px[i + 1] = 0.5f;
            px[i + 2] = 1.0f;
        }
        QVERIFY(writeImageFile(flat, 16, 16, 3, OIIO::TypeDesc::UINT8, px));

        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        SceneDescription on = sphereOnGround(kRadius, 0.8f);
        on.light.enabled = true;
        on.light.position = light;
        on.light.intensity = 10.0f;
        on.light.castsShadows = true;
        on.light.size = 0.01f;
        on.material.clearcoat = 1.0f;
        on.material.clearcoatRoughness = 0.3f;
        on.material.texture(TextureSlot::ClearcoatNormal) = TextureRef{flat, TextureColorSpace::Raw, {}};
        SceneDescription off = on;
        off.light.castsShadows = false;
        const HdrFrame a = h.renderHdr(on, kSize, kSize);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("HAS_CLEARCOAT_NORMAL_MAP") != std::string::npos);
        QVERIFY(h.renderer.lastFrame().shaderKey.find("USE_POINT_SHADOWS") != std::string::npos);
        const HdrFrame b = h.renderHdr(off, kSize, kSize);
        const auto pos = render::renderAov(on, render::RayScene(on, nullptr), render::AovKind::Position, kSize, kSize);
        int dark = 0, lit = 0;
        float worstDark = 0.0f, worstLit = 1.0f;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const size_t i = (size_t(y) * kSize + size_t(x)) * 4;
                const glm::vec3 p(pos[i], pos[i + 1], pos[i + 2]);
                const float offLum = luminance(b.at(x, y));
                if (pos[i + 3] == 0.0f || std::abs(p.y) > 1e-4f || offLum < 1e-4f)
                    continue;
                const glm::vec3 seg = light - p;
                const float s = std::clamp(glm::dot(centre - p, seg) / glm::dot(seg, seg), 0.0f, 1.0f);
                const float miss = glm::length(p + s * seg - centre) - kRadius;
                const float ratio = luminance(a.at(x, y)) / offLum;
                if (miss < -0.04f) {
                    worstDark = std::max(worstDark, ratio);
                    ++dark;
                } else if (miss > 0.04f) {
                    worstLit = std::min(worstLit, ratio);
                    ++lit;
                }
            }
        qInfo("coat normal map bound: %d shadowed ground pixels keep at most %.4f, %d lit keep at least %.4f", dark,
              worstDark, lit, worstLit);
        QVERIFY(dark > 300);
        QVERIFY(lit > 3000);
        QVERIFY(worstDark < 0.05f);
        QVERIFY(worstLit > 0.99f);
    }
};

QTEST_MAIN(ShadowTextureUnitsTest)
#include "test_shadow_texture_units.moc"
