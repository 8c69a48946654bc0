// Masked and blended objects cast shadows (docs/opacity.md): a UV-sphere model over the ground under
// a small point light, each ground pixel's shadow measured as its ratio to the frame without shadows,
// at pixel centres whose world positions come from the RayScene (render/ray_scene.h).
//  - mask with a checker alpha (8 x 3 cells in u, v): ground pixels whose segment to the light meets
//    the sphere on an opaque cell are shadowed, those meeting it only on clear cells are lit;
//  - blend: the umbra darkens by the opacity (0.5: half of the opaque sphere's), opacity 0 casts
//    nothing, and the dither is the same on every frame; the sun's shadow too;
//  - opaque casters stay on the plain depth program (no alpha-test define is ever compiled).
#include "geometry/primitives.h"
#include "math/constants.h"
#include "math/shadow_alpha.h"
#include "render/aov_image.h"
#include "render/ray_scene.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 128;
constexpr float kRadius = 0.5f;
const glm::vec3 kCentre(0.0f, 0.8f, 0.0f);
const glm::vec3 kLight(0.7f, 2.5f, 0.4f);
constexpr int kCellsU = 8, kCellsV = 3; // an odd count in v: the same checker whichever way v runs

// The checker's alpha at (u, v): 1 on cells whose indices sum to an even number.
float checkerAlpha(float u, float v)
{
    const int cu = int(std::floor(u * kCellsU)), cv = int(std::floor(v * kCellsV));
    return (cu + cv) % 2 == 0 ? 1.0f : 0.0f;
}

std::shared_ptr<ModelData> sphereCaster(AlphaMode mode, float opacity, bool checker)
{
    auto model = sphereMeshModel(kRadius, kCentre, 96, 48);
    ModelMaterial m;
    m.material.baseColor = glm::vec3(0.5f);
    m.material.roughness = 1.0f;
    m.baseColorFactor = glm::vec4(0.5f, 0.5f, 0.5f, opacity);
    m.alphaMode = mode;
    m.alphaCutoff = 0.5f;
    m.doubleSided = true;
    if (checker) {
        auto image = std::make_shared<ModelImage>();
        image->name = "checker";
        image->width = 64;
        image->height = 48;
        for (int y = 0; y < image->height; ++y)
            for (int x = 0; x < image->width; ++x) {
                const float a = checkerAlpha((float(x) + 0.5f) / float(image->width), (float(y) + 0.5f) / float(image->height));
                image->pixels.insert(image->pixels.end(), {200, 200, 200, std::uint8_t(a * 255.0f)});
            }
        ModelTexture t;
        t.image = image;
        t.srgb = true;
        model->textures.push_back(t);
        m.baseColor.texture = 0;
    }
    model->materials.push_back(m);
    model->primitives[0].material = 0;
    return model;
}

SceneDescription shadowScene()
{
    SceneDescription s = sphereOnGround(kRadius, kCentre.y);
    s.objects.showSphere = false;
    s.objects.showModel = true;
    s.light.enabled = true;
    s.light.position = kLight;
    s.light.intensity = 10.0f;
    s.light.castsShadows = true;
    s.light.size = 0.01f;
    return s;
}

struct GroundPixel {
    glm::vec3 p;
    float ratio = 1.0f; // with shadows / without
};

// The ground pixels the opaque sphere leaves visible (the same pixels in every variant: the AOV is of
// the opaque sphere), with their shadow ratio in `model`'s frame.
std::vector<GroundPixel> ground(HeadlessRenderer& h, const std::shared_ptr<ModelData>& model, HdrFrame* shadowed = nullptr)
{
    const SceneDescription scene = shadowScene();
    SceneDescription off = scene;
    off.light.castsShadows = false;
    h.renderer.setModel(model);
    const HdrFrame with = h.renderHdr(scene, kSize, kSize), without = h.renderHdr(off, kSize, kSize);
    if (shadowed)
        *shadowed = with;
    const auto opaque = sphereCaster(AlphaMode::Opaque, 1.0f, false);
    const render::RayScene rays(scene, opaque.get());
    const auto pos = render::renderAov(scene, rays, render::AovKind::Position, kSize, kSize);
    std::vector<GroundPixel> out;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const size_t i = (size_t(y) * kSize + size_t(x)) * 4;
            const glm::vec3 p(pos[i], pos[i + 1], pos[i + 2]);
            const float lit = luminance(without.at(x, y));
            if (pos[i + 3] == 0.0f || std::abs(p.y) > 1e-4f || lit <= 1e-4f)
                continue;
            out.push_back({p, luminance(with.at(x, y)) / lit});
        }
    return out;
}

// Where the segment from p to the light meets the sphere: the parameters of its entry and exit
// (false when it misses, or passes within `margin` of the silhouette).
bool segmentHits(const glm::vec3& p, float margin, float* t0, float* t1)
{
    const glm::vec3 d = kLight - p, o = p - kCentre;
    const float a = glm::dot(d, d), b = 2.0f * glm::dot(o, d), c = glm::dot(o, o) - kRadius * kRadius;
    const float s = glm::dot(-o, d) / a;
    const float miss = glm::length(o + s * d) - kRadius;
    if (miss > -margin)
        return false;
    const float root = std::sqrt(b * b - 4.0f * a * c);
    *t0 = (-b - root) / (2.0f * a);
    *t1 = (-b + root) / (2.0f * a);
    return true;
}

// The checker alpha where the segment crosses the sphere at parameter t; false near a cell's edge.
bool alphaAt(const glm::vec3& p, float t, float* alpha)
{
    const glm::vec3 n = glm::normalize(p + t * (kLight - p) - kCentre);
    float u = std::atan2(n.x, n.z) / float(kTwoPi);
    u = u < 0.0f ? u + 1.0f : u;
    const float v = std::acos(std::clamp(n.y, -1.0f, 1.0f)) / float(kPi);
    const auto nearEdge = [](float x, int cells) {
        const float f = x * float(cells) - std::floor(x * float(cells));
        return f < 0.15f || f > 0.85f;
    };
    if (nearEdge(u, kCellsU) || nearEdge(v, kCellsV))
        return false;
    *alpha = checkerAlpha(u, v);
    return true;
}

// A black environment whose maps carry a sun 50 degrees up: only the sun lights the frame.
std::shared_ptr<EnvironmentMaps> sunOnly(const glm::vec3& direction)
{
    auto maps = makeConstantEnvironment(glm::vec3(0.0f));
    maps->sun.present = true;
    maps->sun.direction = direction;
    maps->sun.angularRadius = glm::radians(0.5f);
    maps->sun.irradiance = glm::vec3(3.0f);
    return maps;
}

// Mean (1 - ratio) over the ground pixels well inside the sphere's umbra.
double umbraDarkening(const std::vector<GroundPixel>& px, int* count)
{
    double sum = 0.0;
    *count = 0;
    for (const GroundPixel& g : px) {
        float t0, t1;
        if (!segmentHits(g.p, 0.08f, &t0, &t1))
            continue;
        sum += 1.0 - double(g.ratio);
        ++*count;
    }
    return *count ? sum / *count : 0.0;
}
} // namespace

class AlphaShadowsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // The CPU reference of the dither: every 4 x 4 block covers round(16 opacity) texels, within 1/32
    // of the opacity; 0 covers none and 1 all; at 0.5 each 2 x 2 quad holds 2 (an even spread).
    void ditherCoversTheOpacity()
    {
        double worst = 0.0;
        for (int i = 0; i <= 100; ++i) {
            const float a = float(i) / 100.0f;
            worst = std::max(worst, std::abs(double(shadow::shadowDitherCoverage(a)) - double(a)));
        }
        qInfo("dither coverage: worst |coverage - opacity| %.4f over opacity 0..1 (bound 1/32)", worst);
        QVERIFY(worst <= 1.0 / 32.0 + 1e-6);
        QCOMPARE(shadow::shadowDitherCoverage(0.0f), 0.0f);
        QCOMPARE(shadow::shadowDitherCoverage(1.0f), 1.0f);
        for (std::uint32_t qy = 0; qy < 4; qy += 2)
            for (std::uint32_t qx = 0; qx < 4; qx += 2) {
                int n = 0;
                for (std::uint32_t y = qy; y < qy + 2; ++y)
                    for (std::uint32_t x = qx; x < qx + 2; ++x)
                        n += shadow::shadowDitherCovers(0.5f, x, y) ? 1 : 0;
                QCOMPARE(n, 2);
            }
        QVERIFY(shadow::shadowMaskCovers(0.5f, 0.5f) && !shadow::shadowMaskCovers(0.49f, 0.5f));
    }

    void maskCheckerCastsACheckerShadow()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        const auto px = ground(h, sphereCaster(AlphaMode::Mask, 1.0f, true));
        int shadowed = 0, shadowedRight = 0, lit = 0, litRight = 0;
        for (const GroundPixel& g : px) {
            float t0, t1, a0, a1;
            if (!segmentHits(g.p, 0.03f, &t0, &t1) || !alphaAt(g.p, t0, &a0) || !alphaAt(g.p, t1, &a1))
                continue;
            // The depth pass draws both faces: an opaque cell at either crossing blocks the light.
            if (a0 > 0.5f || a1 > 0.5f) {
                ++shadowed;
                shadowedRight += g.ratio < 0.3f ? 1 : 0;
            } else {
                ++lit;
                litRight += g.ratio > 0.7f ? 1 : 0;
            }
        }
        qInfo("checker mask: %d of %d ground pixels predicted shadowed are (ratio < 0.3), %d of %d predicted lit "
              "are (ratio > 0.7)",
              shadowedRight, shadowed, litRight, lit);
        QVERIFY(shadowed > 40 && lit > 40);
        QVERIFY(shadowedRight >= 0.9 * shadowed);
        QVERIFY(litRight >= 0.9 * lit);
    }

    // The sun's shadow pass takes the same casters and depth variants: a blended sphere of opacity 0.5
    // darkens the sun's umbra by half of the opaque one's.
    void sunShadowFollowsTheOpacity()
    {
        const glm::vec3 sun = glm::normalize(glm::vec3(0.55f, 0.77f, 0.32f)); // about 50 degrees up
        HeadlessRenderer h(sunOnly(sun));
        SceneDescription scene = shadowScene();
        scene.light.enabled = false;
        scene.environment.background = BackgroundMode::SolidColor;
        scene.environment.backgroundColor = glm::vec3(0.0f);
        SceneDescription off = scene;
        off.environment.sunShadows = false;
        const auto opaque = sphereCaster(AlphaMode::Opaque, 1.0f, false);
        const render::RayScene rays(scene, opaque.get());
        const auto pos = render::renderAov(scene, rays, render::AovKind::Position, kSize, kSize);
        double darkening[2] = {0.0, 0.0};
        int n = 0;
        for (int variant = 0; variant < 2; ++variant) {
            h.renderer.setModel(variant == 0 ? opaque : sphereCaster(AlphaMode::Blend, 0.5f, false));
            const HdrFrame with = h.renderHdr(scene, kSize, kSize), without = h.renderHdr(off, kSize, kSize);
            n = 0;
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x) {
                    const size_t i = (size_t(y) * kSize + size_t(x)) * 4;
                    const glm::vec3 p(pos[i], pos[i + 1], pos[i + 2]);
                    const float lit = luminance(without.at(x, y));
                    if (pos[i + 3] == 0.0f || std::abs(p.y) > 1e-4f || lit <= 1e-4f)
                        continue;
                    // Well inside the umbra: the ray toward the sun passes 0.08 inside the silhouette.
                    const glm::vec3 o = kCentre - p;
                    const float t = glm::dot(o, sun);
                    if (t <= 0.0f || glm::length(o - t * sun) - kRadius > -0.08f)
                        continue;
                    darkening[variant] += 1.0 - double(luminance(with.at(x, y)) / lit);
                    ++n;
                }
            darkening[variant] /= std::max(n, 1);
        }
        qInfo("sun umbra darkening over %d pixels: opaque %.4f, opacity 0.5 %.4f (ratio %.3f)", n, darkening[0],
              darkening[1], darkening[1] / darkening[0]);
        QVERIFY(n > 100);
        QVERIFY(darkening[0] > 0.95);
        QVERIFY2(std::abs(darkening[1] / darkening[0] - 0.5) < 0.05, qPrintable(QString::number(darkening[1])));
    }

    void blendShadowFollowsTheOpacity()
    {
        HeadlessRenderer h(makeConstantEnvironment(glm::vec3(0.0f)));
        int nOpaque = 0, nHalf = 0, nClear = 0;
        const double opaque = umbraDarkening(ground(h, sphereCaster(AlphaMode::Opaque, 1.0f, false)), &nOpaque);
        QVERIFY2(!h.shaders.anyProgramDefines("SHADOW_ALPHA_MASK") && !h.shaders.anyProgramDefines("SHADOW_ALPHA_DITHER"),
                 "opaque casters use the plain depth program");
        HdrFrame first;
        const double half = umbraDarkening(ground(h, sphereCaster(AlphaMode::Blend, 0.5f, false), &first), &nHalf);
        QVERIFY(h.shaders.anyProgramDefines("SHADOW_ALPHA_DITHER"));
        // Stable: the next frame of the same scene has the same shadow, pixel for pixel.
        const HdrFrame again = h.renderHdr(shadowScene(), kSize, kSize);
        double diff = 0.0;
        for (size_t i = 0; i < again.rgb.size(); ++i)
            diff = std::max(diff, double(std::abs(again.rgb[i] - first.rgb[i])));
        QVERIFY2(diff == 0.0, qPrintable(QString::number(diff)));
        const double clear = umbraDarkening(ground(h, sphereCaster(AlphaMode::Blend, 0.0f, false)), &nClear);
        qInfo("umbra darkening (1 - shadowed / unshadowed, mean over %d pixels): opaque %.4f, opacity 0.5 %.4f "
              "(ratio %.3f), opacity 0 %.4f",
              nOpaque, opaque, half, half / opaque, clear);
        QVERIFY(nOpaque > 100 && nHalf == nOpaque && nClear == nOpaque);
        QVERIFY(opaque > 0.95);
        // The dither covers exactly 8 of 16 texels; the PCF taps average it over a few texels per
        // pixel, so the mean over the umbra is within 0.05 of half.
        QVERIFY2(std::abs(half / opaque - 0.5) < 0.05, qPrintable(QString::number(half / opaque)));
        QVERIFY(clear < 0.005);
    }
};

QTEST_GUILESS_MAIN(AlphaShadowsTest)
#include "test_alpha_shadows.moc"
