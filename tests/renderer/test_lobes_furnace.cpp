// White furnace of the layered lobes on the GPU (docs/lobe-*.md): a white sphere in a constant
// environment of radiance 1, no light, for each lobe alone and all together, on dielectric and metal
// bases at roughness 0..1. Every sphere pixel must lie in [0.8, 1 + kLobeTolerance]: layering may
// absorb energy, never create it. Also: each lobe's permutation bit is set exactly when its factor
// makes it matter, so a material with every lobe off compiles the program it always did.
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

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
// Above 1: the RGBA16F target's rounding (2^-10 either side of 1) and fp32 shading, as the base's
// furnace test (2e-3), plus the coat's split sum: F0 A + B of the BRDF LUT (1024 samples per texel,
// ~1e-3 of its integral) against the analytic Schlick F(NdotV) the base is dimmed by. 5e-3 still
// catches a lobe that adds its light without taking it from below (that excess is >= 0.04).
constexpr float kLobeTolerance = 5e-3f;

enum Lobes { Coat = 1, Sheen = 2, Specular = 4, Iridescence = 8, All = 15 };

struct Extremes {
    float min = 1e9f, max = -1e9f;
};

Extremes sphereExtremes(const HdrFrame& f)
{
    Extremes e;
    const float r = 0.25f * float(std::min(f.width, f.height));
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const float dx = float(x) + 0.5f - 0.5f * float(f.width), dy = float(y) + 0.5f - 0.5f * float(f.height);
            if (dx * dx + dy * dy > r * r)
                continue;
            for (int c = 0; c < 3; ++c) {
                e.min = std::min(e.min, f.at(x, y)[c]);
                e.max = std::max(e.max, f.at(x, y)[c]);
            }
        }
    return e;
}

void addLobes(Material& m, int lobes, float roughness)
{
    if (lobes & Coat) {
        m.clearcoat = 1.0f;
        m.clearcoatRoughness = roughness;
    }
    if (lobes & Sheen) {
        m.sheenColor = glm::vec3(1.0f);
        m.sheenRoughness = roughness;
    }
    if (lobes & Specular) {
        m.specular = 0.5f;
        m.specularColor = glm::vec3(1.0f, 0.5f, 0.25f);
    }
    if (lobes & Iridescence) { // a 100..320 nm film (the maximum without a thickness map), docs/lobe-iridescence.md
        m.iridescence = 1.0f;
        m.iridescenceThickness = glm::vec2(100.0f, 320.0f);
    }
}

std::string keyOf(const Material& m)
{
    return render::materialKey(ShaderKey{}, m, render::MaterialTextures{}).toString();
}
} // namespace

class LobesFurnaceTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void whiteFurnacePerLobe_data()
    {
        QTest::addColumn<int>("lobes");
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("roughness");
        const std::pair<int, const char*> lobes[] = {{Coat, "coat"}, {Sheen, "sheen"}, {Specular, "specular"},
                                                        {Iridescence, "iridescence"}, {All, "all"}};
        for (const auto& [l, name] : lobes)
            for (float metallic : {0.0f, 1.0f})
                for (float roughness : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f})
                    QTest::addRow("%s %s r=%.2f", name, metallic > 0 ? "metal" : "dielectric", double(roughness))
                        << l << metallic << roughness;
    }
    void whiteFurnacePerLobe()
    {
        QFETCH(int, lobes);
        QFETCH(float, metallic);
        QFETCH(float, roughness);
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = bareScene();
        scene.material.baseColor = glm::vec3(1.0f);
        scene.material.metallic = metallic;
        scene.material.roughness = roughness;
        addLobes(scene.material, lobes, roughness);
        scene.options.multiScatter = true;
        const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
        const Extremes e = sphereExtremes(f);
        const std::string key = gpu.renderer.lastFrame().shaderKey;
        qInfo("lobe furnace %d metallic %.0f roughness %.2f: min %.5f max %.5f (%s)", lobes, double(metallic),
              double(roughness), double(e.min), double(e.max), key.c_str());
        QVERIFY2(e.min >= 0.8f && e.max <= 1.0f + kLobeTolerance,
                 qPrintable(QString("min %1 max %2").arg(e.min, 0, 'g', 7).arg(e.max, 0, 'g', 7)));
        QCOMPARE(key.find("MATERIAL_CLEARCOAT") != std::string::npos, bool(lobes & Coat));
        QCOMPARE(key.find("MATERIAL_SHEEN") != std::string::npos, bool(lobes & Sheen));
        QCOMPARE(key.find("MATERIAL_SPECULAR") != std::string::npos, bool(lobes & Specular));
        QCOMPARE(key.find("MATERIAL_IRIDESCENCE") != std::string::npos, bool(lobes & Iridescence));
    }

    // The key of a material whose lobes are all at glTF's defaults is the key it had before the
    // lobes existed, whatever their other (inert) parameters say: off costs nothing.
    void keyIsUnchangedWhenLobesAreOff()
    {
        Material m;
        const std::string plain = keyOf(m);
        m.clearcoatRoughness = 0.7f;
        m.sheenRoughness = 0.3f;
        QCOMPARE(keyOf(m), plain);
        m.iridescenceIor = 1.8f;
        m.iridescenceThickness = glm::vec2(10.0f, 900.0f);
        QCOMPARE(keyOf(m), plain);
        QVERIFY(!clearcoatOn(m) && !sheenOn(m) && !specularOn(m) && !iridescenceOn(m));
        render::MaterialTextures coatNormalOnly;
        coatNormalOnly.ids[size_t(TextureSlot::ClearcoatNormal)] = 1; // a coat map without a coat
        QCOMPARE(render::materialKey(ShaderKey{}, m, coatNormalOnly).toString(), plain);
        m.clearcoat = 0.5f;
        QCOMPARE(keyOf(m), std::string("MATERIAL_CLEARCOAT"));
        QCOMPARE(render::materialKey(ShaderKey{}, m, coatNormalOnly).toString(),
                 std::string("MATERIAL_CLEARCOAT|HAS_CLEARCOAT_NORMAL_MAP"));
        m = Material{};
        m.sheenColor = glm::vec3(0.0f, 0.0f, 0.1f);
        QCOMPARE(keyOf(m), std::string("MATERIAL_SHEEN"));
        m = Material{};
        m.specularColor = glm::vec3(1.0f, 0.9f, 1.0f);
        QCOMPARE(keyOf(m), std::string("MATERIAL_SPECULAR"));
    }

    // A lobe that is on changes the picture: head on, in a constant white environment, the coat adds
    // its F0 = 0.04 and dims the dark base by 4 % (+0.038 measured), the sheen adds its albedo
    // (+0.033), specular 0 removes the dielectric's 0.04 reflection (-0.035).
    void lobesAreVisible()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = bareScene();
        scene.material.baseColor = glm::vec3(0.05f, 0.02f, 0.02f);
        scene.material.roughness = 0.5f;
        scene.options.multiScatter = true;
        const auto centre = [&](const SceneDescription& s) {
            return gpu.renderHdr(s, kSize, kSize).at(kSize / 2, kSize / 2)[1];
        };
        const float plain = centre(scene);
        SceneDescription coated = scene;
        coated.material.clearcoat = 1.0f;
        SceneDescription velvet = scene;
        velvet.material.sheenColor = glm::vec3(1.0f);
        velvet.material.sheenRoughness = 0.5f;
        SceneDescription matte = scene;
        matte.material.specular = 0.0f;
        const float coat = centre(coated), sheen = centre(velvet), noSpecular = centre(matte);
        qInfo("centre green: plain %.4f, coat %.4f, sheen %.4f, specular 0 %.4f", double(plain), double(coat),
              double(sheen), double(noSpecular));
        QVERIFY2(coat > plain + 0.02f, "the coat reflects on top of the base");
        QVERIFY2(sheen > plain + 0.02f, "the sheen adds its albedo");
        QVERIFY2(noSpecular < plain - 0.02f, "specular 0 takes the dielectric's reflection away");
    }

    // The coat's own normal map: a flat one (the tangent-space +Z, 8-bit 128/128/255) leaves the
    // coat as it was without a map (to the 8-bit encoding's tilt, < 0.4 degrees); a tilted one moves
    // the coat's reflection and nothing else: the base's normal map slot stays empty all along.
    void coatNormalMapTiltsTheCoatOnly()
    {
        TempDir dir;
        const auto writeNormal = [&](const std::string& name, glm::vec3 n) {
            std::vector<float> px;
            for (int i = 0; i < 4 * 4; ++i)
                px.insert(px.end(), {n.x * 0.5f + 0.5f, n.y * 0.5f + 0.5f, n.z * 0.5f + 0.5f});
            QVERIFY(writeImageFile(dir.file(name), 4, 4, 3, OIIO::TypeDesc::UINT8, px));
        };
        writeNormal("flat.png", glm::vec3(0.0f, 0.0f, 1.0f));
        writeNormal("tilted.png", glm::normalize(glm::vec3(0.6f, 0.0f, 0.8f)));
        // A point light and no environment: the coat's highlight moves smoothly with its normal.
        HeadlessRenderer gpu;
        SceneDescription scene = bareScene();
        scene.options.msaaSamples = 1;
        scene.light.enabled = true;
        scene.light.position = glm::vec3(2.0f, 1.5f, 2.5f);
        scene.light.intensity = 8.0f;
        scene.material.baseColor = glm::vec3(0.05f);
        scene.material.clearcoat = 1.0f;
        scene.material.clearcoatRoughness = 0.3f;
        const HdrFrame none = gpu.renderHdr(scene, kSize, kSize);
        scene.material.texture(TextureSlot::ClearcoatNormal) = TextureRef{dir.file("flat.png"), TextureColorSpace::Raw, {}};
        const HdrFrame flat = gpu.renderHdr(scene, kSize, kSize);
        const std::string key = gpu.renderer.lastFrame().shaderKey;
        scene.material.texture(TextureSlot::ClearcoatNormal) = TextureRef{dir.file("tilted.png"), TextureColorSpace::Raw, {}};
        const HdrFrame tilted = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY2(key.find("HAS_CLEARCOAT_NORMAL_MAP") != std::string::npos, key.c_str());
        QVERIFY(key.find("HAS_NORMAL_MAP") == std::string::npos);
        double flatDiff = 0.0, tiltDiff = 0.0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                for (int c = 0; c < 3; ++c) {
                    flatDiff = std::max(flatDiff, double(std::abs(flat.at(x, y)[c] - none.at(x, y)[c])));
                    tiltDiff = std::max(tiltDiff, double(std::abs(tilted.at(x, y)[c] - none.at(x, y)[c])));
                }
        qInfo("coat normal map: flat map vs none, worst %.5f; tilted vs none, worst %.4f", flatDiff, tiltDiff);
        // The flat map's 8-bit tilt (1 / 255 of the tangent XY) and the derivative tangent frame move
        // the highlight by a fraction of a pixel; the 37-degree tilt moves it across the sphere.
        QVERIFY2(flatDiff < 0.1 * tiltDiff, qPrintable(QString("%1 vs %2").arg(flatDiff).arg(tiltDiff)));
        QVERIFY2(tiltDiff > 0.05, qPrintable(QString::number(tiltDiff)));
    }
};

QTEST_GUILESS_MAIN(LobesFurnaceTest)
#include "test_lobes_furnace.moc"
