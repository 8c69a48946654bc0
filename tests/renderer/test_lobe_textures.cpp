// The lobes' factor textures (glTF clearcoatTexture R, clearcoatRoughnessTexture G, sheenColorTexture
// RGB, sheenRoughnessTexture A, specularTexture A, specularColorTexture RGB): each multiplies its
// factor. A texture whose top half holds 0 and bottom half 1 in its channel (the other channels the
// opposite, so a wrong channel shows) must render like the untextured material with factor x 0 on
// one half of the sphere and factor x 1 on the other, pixel for pixel, away from the seam. This is
// the CPU side's reference: the untextured factor product is what the shader must reproduce.
#include "material/material_lobes.h"
#include "render/material_gpu.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 96;
constexpr int kTexture = 128;

// A kTexture square RGBA PNG: rows of the top half hold 0 in `channel`, the bottom half 1; every other
// channel holds the opposite (colour slots, channel -1: all of R, G, B hold the half's value).
std::string writeHalves(const TempDir& dir, const std::string& name, int channel)
{
    std::vector<float> px;
    for (int y = 0; y < kTexture; ++y)
        for (int x = 0; x < kTexture; ++x) {
            const float v = y < kTexture / 2 ? 0.0f : 1.0f;
            for (int c = 0; c < 4; ++c)
                px.push_back(channel < 0 ? (c < 3 ? v : 1.0f) : (c == channel ? v : 1.0f - v));
        }
    const std::string path = dir.file(name);
    if (!writeImageFile(path, kTexture, kTexture, 4, OIIO::TypeDesc::UINT8, px))
        qFatal("cannot write %s", path.c_str());
    return path;
}

struct Case {
    const char* name;
    TextureSlot slot;
    int channel;                              // -1: RGB colour
    std::function<void(Material&, float)> set; // the material with the texture's value v folded in
};

SceneDescription lobeScene()
{
    SceneDescription s = bareScene();
    s.options.msaaSamples = 1;
    s.light.enabled = true;
    s.light.position = glm::vec3(1.5f, 2.0f, 3.0f);
    s.light.intensity = 6.0f;
    s.material.baseColor = glm::vec3(0.1f, 0.05f, 0.03f);
    s.material.roughness = 0.5f;
    return s;
}

} // namespace

class LobeTexturesTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

    // Renders the textured material and the two untextured ones; checks each significant pixel
    // matches one of them, and that the matches split the sphere into its top and bottom halves.
    void checkHalves(const Case& c)
    {
        TempDir dir;
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription zero = lobeScene(), one = lobeScene(), textured = lobeScene();
        c.set(zero.material, 0.0f);
        c.set(one.material, 1.0f);
        c.set(textured.material, -1.0f); // the factor alone, the texture below multiplies it
        textured.material.texture(c.slot).path = writeHalves(dir, std::string(c.name) + ".png", c.channel);
        const HdrFrame a = gpu.renderHdr(zero, kSize, kSize);
        const HdrFrame b = gpu.renderHdr(one, kSize, kSize);
        const HdrFrame t = gpu.renderHdr(textured, kSize, kSize);
        const std::string key = gpu.renderer.lastFrame().shaderKey;
        int significant = 0, matchZero = 0, matchOne = 0, neither = 0;
        int zeroTop = 0, oneTop = 0; // matches in the top half of the frame
        double worst = 0.0;    // the worst of min(da, db) away from the equator's seam and the poles' wrap
        const float radius = 0.25f * float(kSize); // the sphere's radius on screen (bareScene)
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const glm::vec3 va = a.at(x, y), vb = b.at(x, y), vt = t.at(x, y);
                const float scale = std::max({1e-3f, luminance(va), luminance(vb)});
                if (std::abs(luminance(va) - luminance(vb)) < 0.05f * scale)
                    continue; // the two halves look alike here: nothing to tell apart
                ++significant;
                const float da = glm::length(vt - va) / scale, db = glm::length(vt - vb) / scale;
                const float dy = std::abs(float(y) + 0.5f - 0.5f * float(kSize));
                if (dy >= 6.0f && dy <= 0.8f * radius)
                    worst = std::max(worst, double(std::min(da, db)));
                if (da < 0.02f) {
                    ++matchZero;
                    zeroTop += y < kSize / 2;
                } else if (db < 0.02f) {
                    ++matchOne;
                    oneTop += y < kSize / 2;
                } else {
                    ++neither;
                }
            }
        qInfo("%s (%s): %d pixels differ between factor x 0 and x 1; textured matches x 0 on %d (%d in the top "
              "half), x 1 on %d (%d in the top half), neither on %d (the seam); worst away from the seam %.2e",
              c.name, key.c_str(), significant, matchZero, zeroTop, matchOne, oneTop, neither, worst);
        QVERIFY2(significant > 400, c.name);
        // Each half is a good part of the sphere, the seam (the equator's filtered band and the poles,
        // where the repeating texture wraps) a small one.
        QVERIFY2(matchZero > significant / 5 && matchOne > significant / 5, c.name);
        QVERIFY2(neither < significant / 5, c.name);
        // One value per half: all (but the pole's wrap band) on the same side, opposite each other.
        const bool zeroOnTop = zeroTop > matchZero / 2;
        const int zeroWrong = zeroOnTop ? matchZero - zeroTop : zeroTop;
        const int oneWrong = zeroOnTop ? oneTop : matchOne - oneTop;
        QVERIFY2(zeroWrong < matchZero / 10 && oneWrong < matchOne / 10, c.name);
        // Away from the seam the texture reads exactly 0 or 1, so the product is the factor's: the
        // same pixel up to the RGBA16F frame's rounding (2^-11 relative).
        QVERIFY2(worst < 2e-3, qPrintable(QString("%1: %2").arg(c.name).arg(worst)));
    }

private slots:
    void initTestCase() { m_context = requireContext(); }

    void clearcoat()
    {
        checkHalves({"clearcoat", TextureSlot::Clearcoat, 0, [](Material& m, float v) {
                         m.clearcoat = v < 0.0f ? 1.0f : v;
                         m.clearcoatRoughness = 0.1f;
                     }});
    }
    void clearcoatRoughness()
    {
        checkHalves({"clearcoatRoughness", TextureSlot::ClearcoatRoughness, 1, [](Material& m, float v) {
                         m.clearcoat = 1.0f;
                         m.clearcoatRoughness = v < 0.0f ? 0.8f : 0.8f * v;
                     }});
    }
    void sheenColor()
    {
        checkHalves({"sheenColor", TextureSlot::SheenColor, -1, [](Material& m, float v) {
                         m.sheenColor = glm::vec3(v < 0.0f ? 1.0f : std::max(v, 1e-6f));
                         m.sheenRoughness = 0.5f;
                     }});
    }
    void sheenRoughness()
    {
        checkHalves({"sheenRoughness", TextureSlot::SheenRoughness, 3, [](Material& m, float v) {
                         m.sheenColor = glm::vec3(1.0f);
                         m.sheenRoughness = v < 0.0f ? 1.0f : v;
                     }});
    }
    void specular()
    {
        checkHalves({"specular", TextureSlot::Specular, 3, [](Material& m, float v) {
                         m.specular = v < 0.0f ? 1.0f : v;
                     }});
    }
    void specularColor()
    {
        checkHalves({"specularColor", TextureSlot::SpecularColor, -1, [](Material& m, float v) {
                         m.specularColor = glm::vec3(v < 0.0f ? 1.0f : v);
                     }});
    }

    // The coat's normal map has a unit of its own: it used to share unit 12 with the point light's
    // shadow depth map, so a coated sphere with a coat normal map read its shadows from the normal map.
    void coatNormalMapLeavesTheShadowAlone()
    {
        TempDir dir;
        std::vector<float> flat;
        for (int i = 0; i < 4 * 4; ++i)
            flat.insert(flat.end(), {0.5f, 0.5f, 1.0f});
        QVERIFY(writeImageFile(dir.file("flat.png"), 4, 4, 3, OIIO::TypeDesc::UINT8, flat));
        // No environment: every pixel is the point light's alone, so shadowed / unshadowed is the
        // shadow's own factor, whatever the (coated) material reflects.
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(0.0f)));
        SceneDescription s = lobeScene();
        s.objects.showPlane = true;
        s.material.clearcoat = 1.0f;
        const auto shadowFactors = [&](bool coatMap) {
            s.material.texture(TextureSlot::ClearcoatNormal) =
                coatMap ? TextureRef{dir.file("flat.png"), TextureColorSpace::Raw, {}} : TextureRef{};
            s.light.castsShadows = true;
            const HdrFrame shadowed = gpu.renderHdr(s, kSize, kSize);
            s.light.castsShadows = false;
            const HdrFrame lit = gpu.renderHdr(s, kSize, kSize);
            std::vector<float> f(size_t(kSize) * size_t(kSize), -1.0f); // -1: too dark to tell
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x)
                    if (luminance(lit.at(x, y)) > 1e-3f)
                        f[size_t(y) * size_t(kSize) + size_t(x)] = luminance(shadowed.at(x, y)) / luminance(lit.at(x, y));
            return f;
        };
        const std::vector<float> none = shadowFactors(false);
        const std::vector<float> mapped = shadowFactors(true);
        const std::string key = gpu.renderer.lastFrame().shaderKey; // the unshadowed frame's
        float worst = 0.0f;
        int shadowed = 0;
        for (size_t i = 0; i < none.size(); ++i) {
            if (none[i] < 0.0f || mapped[i] < 0.0f)
                continue;
            shadowed += none[i] < 0.5f;
            worst = std::max(worst, std::abs(mapped[i] - none[i]));
        }
        qInfo("coat normal map with point shadows (%s): %d pixels in shadow, shadow factor with the map vs "
              "without: worst %.4f", key.c_str(), shadowed, double(worst));
        QVERIFY2(key.find("HAS_CLEARCOAT_NORMAL_MAP") != std::string::npos, key.c_str());
        QVERIFY(shadowed > 50);  // there is a shadow on the ground to lose
        QVERIFY2(worst < 0.02f, qPrintable(QString::number(worst))); // and the coat's map leaves it alone
    }

    // glTF multiplies: a coat texture under a factor of 0 is no coat, so the bit stays off; a specular
    // texture under the default factor 1 lowers F0, so it turns its bit on.
    void bitsFollowTheProduct()
    {
        Material m;
        m.texture(TextureSlot::Clearcoat).path = "/any/coat.png";
        m.texture(TextureSlot::SheenColor).path = "/any/sheen.png";
        render::MaterialTextures t;
        t.ids[size_t(TextureSlot::Clearcoat)] = 7;
        t.ids[size_t(TextureSlot::SheenColor)] = 8;
        const ShaderKey off = render::materialKey(ShaderKey{}, m, t);
        QVERIFY(!off.has(ShaderFeature::MaterialClearcoat));
        QVERIFY(!off.has(ShaderFeature::MaterialSheen));
        QVERIFY(!off.has(ShaderFeature::MaterialSpecular));
        m.texture(TextureSlot::Specular).path = "/any/spec.png";
        QVERIFY(specularOn(m));
        render::MaterialTextures model; // a glTF model's material: no paths, only the bound texture
        model.ids[size_t(TextureSlot::SpecularColor)] = 9;
        QVERIFY(render::materialKey(ShaderKey{}, Material{}, model).has(ShaderFeature::MaterialSpecular));
    }
};

QTEST_GUILESS_MAIN(LobeTexturesTest)
#include "test_lobe_textures.moc"
