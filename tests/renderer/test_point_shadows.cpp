// Real-time point-light shadows (issue 22, USE_POINT_SHADOWS) against geometry: each frame is
// compared with the same frame without shadows (ratio per pixel), at pixel centres whose world
// positions and normals come from the RayScene (render/ray_scene.h):
//  - ground pixels whose segment to the light crosses the sphere are dark, the others untouched;
//  - a grazing light (5 degrees) over the plane: lit ground pixels keep their value (no acne: the
//    variance of their ratio stays under a bound), the sphere's lit side has no self-shadow acne,
//    and the shadow starts at the contact point (no peter-panning);
//  - a model shadows itself (a roof over a floor, both its triangles);
//  - a larger light widens the penumbra (PCSS); shadows off leave the key without the feature.
#include "geometry/primitives.h"
#include "render/aov_image.h"
#include "render/ray_scene.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 96;
constexpr float kRadius = 0.5f;

SceneDescription shadowScene(float height, const glm::vec3& light, float lightSize)
{
    SceneDescription s = sphereOnGround(kRadius, height);
    s.light.enabled = true;
    s.light.position = light;
    s.light.intensity = 10.0f;
    s.light.castsShadows = true;
    s.light.size = lightSize;
    return s;
}

struct Pixel {
    glm::vec3 p, n;
    bool ground = false;
    float ratio = 1.0f; // shadows on / off
    float off = 0.0f;   // luminance without shadows
};

std::vector<Pixel> pixels(HeadlessRenderer& h, const SceneDescription& scene)
{
    SceneDescription off = scene;
    off.light.castsShadows = false;
    const HdrFrame with = h.renderHdr(scene, kSize, kSize), without = h.renderHdr(off, kSize, kSize);
    const render::RayScene rays(scene, nullptr);
    const auto pos = render::renderAov(scene, rays, render::AovKind::Position, kSize, kSize);
    const auto nor = render::renderAov(scene, rays, render::AovKind::Normal, kSize, kSize);
    std::vector<Pixel> out;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const size_t i = (size_t(y) * kSize + size_t(x)) * 4;
            if (pos[i + 3] == 0.0f)
                continue;
            Pixel px;
            px.p = glm::vec3(pos[i], pos[i + 1], pos[i + 2]);
            px.n = glm::vec3(nor[i], nor[i + 1], nor[i + 2]);
            px.ground = std::abs(px.p.y) < 1e-4f;
            px.off = luminance(without.at(x, y));
            px.ratio = px.off > 1e-6f ? luminance(with.at(x, y)) / px.off : 1.0f;
            out.push_back(px);
        }
    return out;
}

// How far the segment from p to the light passes outside the sphere (negative: it crosses it).
float segmentMiss(const glm::vec3& p, const glm::vec3& light, const glm::vec3& c)
{
    const glm::vec3 seg = light - p;
    const float s = std::clamp(glm::dot(c - p, seg) / glm::dot(seg, seg), 0.0f, 1.0f);
    return glm::length(p + s * seg - c) - kRadius;
}
} // namespace

class PointShadowsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // A small light: outside a 0.04 band around the analytic shadow edge, shadowed ground pixels
    // keep under 5 % of their light and lit ones at least 99 %.
    void groundShadowFollowsTheSphere()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        const glm::vec3 light(0.7f, 2.5f, 0.4f), c(0.0f, 0.8f, 0.0f);
        const auto px = pixels(h, shadowScene(0.8f, light, 0.01f));
        int dark = 0, lit = 0;
        float worstDark = 0.0f, worstLit = 1.0f;
        for (const Pixel& p : px) {
            if (!p.ground || p.off <= 1e-4f)
                continue;
            const float miss = segmentMiss(p.p, light, c);
            if (std::abs(miss) < 0.04f)
                continue;
            if (miss < 0.0f) {
                ++dark;
                worstDark = std::max(worstDark, p.ratio);
            } else {
                ++lit;
                worstLit = std::min(worstLit, p.ratio);
            }
        }
        qInfo("%d shadowed ground pixels (brightest ratio %.4f), %d lit (darkest ratio %.4f)", dark, worstDark, lit,
              worstLit);
        QVERIFY(dark > 100 && lit > 1000);
        QVERIFY(worstDark < 0.05f);
        QVERIFY(worstLit > 0.99f);
    }

    // Light 5 degrees above the horizon at +x, the sphere resting on the plane, seen from the shadow's
    // side: lit ground keeps its value (variance of the ratio under 1e-4: no acne), the long shadow
    // is dark everywhere geometry puts it, from the contact point on (no peter-panning), and the
    // sphere's lit side (NdotL > 0.2) is not self-shadowed.
    void grazingLightHasNoAcneNorPeterPanning()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        const float elevation = glm::radians(5.0f);
        const glm::vec3 c(0.0f, kRadius, 0.0f);
        const glm::vec3 light = c + 6.0f * glm::vec3(std::cos(elevation), std::sin(elevation), 0.0f);
        // Two views: from the shadow's side (the long shadow and its start at the contact point) and
        // from the light's side (the sphere's lit half near its terminator).
        SceneDescription scene = shadowScene(kRadius, light, 0.01f);
        scene.camera.yawDegrees = -90.0f;
        scene.camera.pitchDegrees = 35.0f;
        scene.camera.target = glm::vec3(-1.2f, 0.0f, 0.0f);
        auto px = pixels(h, scene);
        scene.camera.yawDegrees = 60.0f;
        scene.camera.pitchDegrees = 25.0f;
        scene.camera.target = c;
        scene.camera.distance = 3.0f;
        const auto lightSide = pixels(h, scene);
        px.insert(px.end(), lightSide.begin(), lightSide.end());
        double sum = 0.0, sq = 0.0;
        int lit = 0, dark = 0, nearContact = 0, sphereLit = 0;
        float worstSphere = 1.0f, worstDark = 0.0f;
        for (const Pixel& p : px) {
            if (p.off <= 1e-6f)
                continue;
            const glm::vec3 L = glm::normalize(light - p.p);
            if (p.ground) {
                const float miss = segmentMiss(p.p, light, c);
                if (miss > 0.04f) {
                    sum += p.ratio;
                    sq += double(p.ratio) * p.ratio;
                    ++lit;
                } else if (miss < -0.04f) {
                    ++dark;
                    nearContact += glm::length(glm::vec2(p.p.x, p.p.z)) < 0.3f;
                    worstDark = std::max(worstDark, p.ratio);
                }
            } else if (glm::dot(p.n, L) > 0.2f) {
                ++sphereLit;
                worstSphere = std::min(worstSphere, p.ratio);
            }
        }
        const double mean = sum / std::max(lit, 1), variance = sq / std::max(lit, 1) - mean * mean;
        qInfo("grazing: %d lit ground pixels, ratio mean %.5f variance %.2e; %d shadowed (%d within 0.3 of the "
              "contact), brightest ratio %.4f; sphere lit side darkest %.4f over %d",
              lit, mean, variance, dark, nearContact, worstDark, worstSphere, sphereLit);
        QVERIFY(lit > 1000 && dark > 100 && nearContact > 0 && sphereLit > 20);
        QVERIFY(mean > 0.995);
        QVERIFY(variance < 1e-4);
        QVERIFY(worstDark < 0.1f);
        QVERIFY(worstSphere > 0.98f);
    }

    // Self-shadowing on a model: two quads of one model (a 3 x 3 floor and a 0.6 x 0.6 roof 0.5 above
    // it), no preview sphere or plane. Floor pixels whose segment to the light crosses the roof are
    // dark, the others lit (outside a 0.03 band around the roof's shadow edge).
    void modelShadowsItself()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        auto model = std::make_shared<ModelData>();
        ModelPrimitive prim;
        prim.mesh = makeGroundPlane(4, 1.0f);
        model->primitives.push_back(prim);
        ModelInstance floor, roof;
        floor.primitive = roof.primitive = 0;
        floor.world = glm::scale(glm::mat4(1.0f), glm::vec3(3.0f, 1.0f, 3.0f));
        roof.world = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.0f)), glm::vec3(0.6f, 1.0f, 0.6f));
        model->instances = {floor, roof};
        model->boundsMin = glm::vec3(-1.5f, 0.0f, -1.5f);
        model->boundsMax = glm::vec3(1.5f, 0.5f, 1.5f);
        h.renderer.setModel(model);
        // The light stays outside the casters' bounding sphere (the floor reaches 2.1 from the centre).
        SceneDescription scene = shadowScene(0.8f, glm::vec3(0.4f, 4.0f, 0.2f), 0.01f);
        scene.objects.showSphere = false;
        scene.objects.showPlane = false;
        scene.objects.showModel = true;
        scene.objects.applyMaterialToModel = true;
        SceneDescription off = scene;
        off.light.castsShadows = false;
        const HdrFrame with = h.renderHdr(scene, kSize, kSize), without = h.renderHdr(off, kSize, kSize);
        const auto pos = render::renderAov(scene, render::RayScene(scene, model.get()), render::AovKind::Position, kSize, kSize);
        const glm::vec3 light = scene.light.position;
        int dark = 0, lit = 0;
        float worstDark = 0.0f, worstLit = 1.0f;
        glm::vec3 worstAt(0.0f);
        int litBelow = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const size_t i = (size_t(y) * kSize + size_t(x)) * 4;
                const glm::vec3 p(pos[i], pos[i + 1], pos[i + 2]);
                if (pos[i + 3] == 0.0f || std::abs(p.y) > 1e-4f)
                    continue; // the roof, or nothing
                const float off0 = luminance(without.at(x, y));
                if (off0 <= 1e-5f)
                    continue;
                const float ratio = luminance(with.at(x, y)) / off0;
                // Where the segment to the light crosses the roof's plane y = 0.5.
                const glm::vec3 q = p + (0.5f - p.y) / (light.y - p.y) * (light - p);
                const float inside = 0.3f - std::max(std::abs(q.x), std::abs(q.z)); // > 0: under the roof
                if (std::abs(inside) < 0.03f)
                    continue;
                if (inside > 0.0f) {
                    ++dark;
                    worstDark = std::max(worstDark, ratio);
                } else {
                    ++lit;
                    if (ratio < worstLit)
                        worstAt = p;
                    worstLit = std::min(worstLit, ratio);
                    litBelow += ratio < 0.99f;
                }
            }
        qInfo("model: darkest lit pixel at %s, %d lit pixels below 0.99", str(worstAt).constData(), litBelow);
        qInfo("model: %d floor pixels under the roof's shadow (brightest ratio %.4f), %d lit (darkest %.4f)", dark,
              worstDark, lit, worstLit);
        QVERIFY(dark > 100 && lit > 1000);
        QVERIFY(worstDark < 0.05f);
        QVERIFY(worstLit > 0.99f);
    }

    // PCSS: pixels in the penumbra (ratio 0.1 .. 0.9) grow with the light's size.
    void largerLightWidensThePenumbra()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        const glm::vec3 light(0.7f, 2.5f, 0.4f);
        const auto count = [&](float size) {
            int n = 0;
            for (const Pixel& p : pixels(h, shadowScene(0.8f, light, size)))
                n += p.ground && p.ratio > 0.1f && p.ratio < 0.9f;
            return n;
        };
        const int small = count(0.01f), large = count(0.3f);
        qInfo("penumbra pixels: %d with a 0.01 light, %d with a 0.3 light", small, large);
        QVERIFY(large > 2 * small);
    }

    void shadowsOffLeaveTheKey()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        SceneDescription s = shadowScene(0.8f, glm::vec3(0.7f, 2.5f, 0.4f), 0.05f);
        h.renderDisplay(s, 16, 16);
        QVERIFY(QString::fromStdString(h.renderer.lastFrame().shaderKey).contains("USE_POINT_SHADOWS"));
        s.light.castsShadows = false;
        h.renderDisplay(s, 16, 16);
        QVERIFY(!QString::fromStdString(h.renderer.lastFrame().shaderKey).contains("USE_POINT_SHADOWS"));
        s.light.castsShadows = true;
        s.light.enabled = false; // the key drops it with the light
        h.renderDisplay(s, 16, 16);
        QVERIFY(!QString::fromStdString(h.renderer.lastFrame().shaderKey).contains("USE_POINT_SHADOWS"));
    }
};

QTEST_MAIN(PointShadowsTest)
#include "test_point_shadows.moc"
