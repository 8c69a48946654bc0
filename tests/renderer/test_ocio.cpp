// OpenColorIO: the shipped config, texture colour-space conversion, config errors, and the GPU display
// transform against OCIO's own CPU processor.
#include "display/display_pass.h"
#include "display/ocio_config.h"
#include "math/tonemap.h"
#include "renderer/test_display_images.h"
#include "support/headless_renderer.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using lookbench::test::ColourTarget;

namespace {
// OCIO's GPU code evaluates the same ops in float; LUTs go through texture filtering (llvmpipe's is
// float) where the CPU interpolates in code. OCIO's own GPU tests allow ~1e-4..1e-3 for LUT paths;
// we hold 1e-3, a quarter of an 8-bit step.
constexpr float kOcioTolerance = 1e-3f;

// The CPU twin of what display_ocio.frag.glsl does around OCIODisplay(): NaN -> 0, clamp to +-65504
// before, NaN -> 0 and clamp to [0, 1] after.
std::vector<float> cpuDisplay(const OcioConfig& config, const test::RampImage& image, const DisplaySettings& s,
                              std::string* error)
{
    std::vector<float> rgb;
    for (const glm::vec4& t : image.texels)
        for (int c = 0; c < 3; ++c) {
            const float v = std::isnan(t[c]) ? 0.0f : t[c];
            rgb.push_back(std::clamp(v, -tonemap::kMaxTonemapInput, tonemap::kMaxTonemapInput));
        }
    *error = config.applyDisplayCpu(s.ocioDisplay, s.ocioView, s.ocioLook, s.exposureEV, s.ocioGamma, rgb.data(),
                                    rgb.size() / 3);
    for (float& v : rgb)
        v = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
    return rgb;
}

struct Difference {
    float max = 0.0f;
    size_t worst = 0;
};
Difference difference(const std::vector<glm::vec4>& gpu, const std::vector<float>& cpu)
{
    Difference d;
    for (size_t i = 0; i < gpu.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const float e = std::isfinite(gpu[i][c]) ? std::abs(gpu[i][c] - cpu[i * 3 + size_t(c)]) : 1e30f;
            if (e > d.max) {
                d.max = e;
                d.worst = i;
            }
        }
    return d;
}

// A config whose display goes through a 1D LUT (sqrt) and a 3D LUT (a channel mix), to exercise the
// LUT texture path of the GPU transform.
std::string writeLutConfig(const test::TempDir& dir)
{
    std::string spi = "Version 1\nFrom 0.0 1.0\nLength 4096\nComponents 1\n{\n";
    for (int i = 0; i < 4096; ++i)
        spi += "  " + std::to_string(std::sqrt(double(i) / 4095.0)) + "\n";
    spi += "}\n";
    test::writeTextFile(dir.file("shape.spi1d"), spi);
    std::string cube = "LUT_3D_SIZE 17\n";
    for (int b = 0; b < 17; ++b)
        for (int g = 0; g < 17; ++g)
            for (int r = 0; r < 17; ++r) {
                const double R = r / 16.0, G = g / 16.0, B = b / 16.0;
                cube += std::to_string(0.8 * R + 0.2 * G) + " " + std::to_string(G * G) + " " +
                        std::to_string(0.5 * (B + R)) + "\n";
            }
    test::writeTextFile(dir.file("mix.cube"), cube);
    test::writeTextFile(dir.file("config.ocio"), R"(ocio_profile_version: 2
search_path: "."
roles:
  default: linear
  scene_linear: linear
  data: raw
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  LutDisplay:
    - !<View> {name: Lut, colorspace: lut display}
colorspaces:
  - !<ColorSpace>
    name: linear
  - !<ColorSpace>
    name: raw
    isdata: true
  - !<ColorSpace>
    name: lut display
    from_scene_reference: !<GroupTransform>
      children:
        - !<FileTransform> {src: shape.spi1d, interpolation: linear}
        - !<FileTransform> {src: mix.cube, interpolation: linear}
)");
    return dir.file("config.ocio");
}
} // namespace

class OcioTest : public QObject {
    Q_OBJECT
    std::shared_ptr<const OcioConfig> m_builtin;

private slots:
    void initTestCase()
    {
        qunsetenv("OCIO");
        std::string error;
        m_builtin = OcioConfig::builtin(&error);
        QVERIFY2(m_builtin, error.c_str());
    }

    void shippedConfigLists()
    {
        QCOMPARE(m_builtin->displays(), (std::vector<std::string>{"sRGB", "Display P3"}));
        QCOMPARE(m_builtin->views("sRGB"), (std::vector<std::string>{"Standard", "Raw"}));
        QCOMPARE(m_builtin->views("Display P3"), (std::vector<std::string>{"Standard", "Raw"}));
        QCOMPARE(m_builtin->looks(), std::vector<std::string>{"Brighter"});
        const auto spaces = m_builtin->colourSpaces();
        for (const char* name : {"Linear Rec.709 (sRGB)", "sRGB - Texture", "ACEScg", "Raw"})
            QVERIFY2(std::find(spaces.begin(), spaces.end(), name) != spaces.end(), name);
        QCOMPARE(m_builtin->workingSpace(), std::string("Linear Rec.709 (sRGB)"));
        QCOMPARE(m_builtin->defaultDisplay(), std::string("sRGB"));
        QCOMPARE(m_builtin->defaultView("sRGB"), std::string("Standard"));
        QVERIFY(m_builtin->isData("Raw"));
        QVERIFY(!m_builtin->isData("sRGB - Texture"));
    }

    void textureColourSpacesConvertToWorkingSpace()
    {
        // sRGB 0.5 decodes to 0.214041 (IEC 61966-2-1); 1e-5 is float rounding of OCIO's power.
        std::vector<float> px = {0.5f, 0.0f, 1.0f};
        QCOMPARE(m_builtin->convertToWorkingSpace("sRGB - Texture", px.data(), 1), std::string());
        QVERIFY(std::abs(px[0] - 0.214041f) <= 1e-5f && std::abs(px[1]) <= 1e-7f && std::abs(px[2] - 1.0f) <= 1e-5f);
        // ACEScg red is outside Rec.709: the AP1 -> Rec.709 (Bradford D60 -> D65) matrix's first column.
        px = {1.0f, 0.0f, 0.0f};
        QCOMPARE(m_builtin->convertToWorkingSpace("ACEScg", px.data(), 1), std::string());
        QVERIFY(std::abs(px[0] - 1.705051f) <= 1e-5f && std::abs(px[1] + 0.130256f) <= 1e-5f &&
                std::abs(px[2] + 0.024003f) <= 1e-5f);
        // Non-colour data is never converted.
        px = {0.5f, 0.25f, 2.0f};
        QCOMPARE(m_builtin->convertToWorkingSpace("Raw", px.data(), 1), std::string());
        QCOMPARE(px, (std::vector<float>{0.5f, 0.25f, 2.0f}));
        const std::string error = m_builtin->convertToWorkingSpace("Rec.2100 PQ", px.data(), 1);
        QVERIFY2(error.find("Rec.2100 PQ") != std::string::npos && error.find("config.ocio") != std::string::npos,
                 error.c_str());
    }

    void textureUsageDecidesConversion()
    {
        QCOMPARE(m_builtin->defaultTextureColourSpace(), std::string("sRGB - Texture"));
        std::vector<float> albedo = {0.5f, 0.5f, 0.5f};
        QCOMPARE(m_builtin->convertTexture(TextureUsage::Colour, "", albedo.data(), 1), std::string());
        QVERIFY(std::abs(albedo[1] - 0.214041f) <= 1e-5f);
        // A normal map stays raw even when a colour space is (wrongly) named for it.
        std::vector<float> normal = {0.5f, 0.5f, 1.0f};
        QCOMPARE(m_builtin->convertTexture(TextureUsage::NonColour, "sRGB - Texture", normal.data(), 1), std::string());
        QCOMPARE(normal, (std::vector<float>{0.5f, 0.5f, 1.0f}));
    }

    void brokenConfigIsReportedAndPreviousStays()
    {
        test::TempDir dir;
        test::writeTextFile(dir.file("broken.ocio"), "ocio_profile_version: 2\ncolorspaces: [this is not\n");
        std::string error;
        QVERIFY(!OcioConfig::loadFile(dir.file("broken.ocio"), &error));
        QVERIFY2(error.rfind(dir.file("broken.ocio"), 0) == 0 && error.size() > dir.file("broken.ocio").size() + 4,
                 error.c_str());
        QVERIFY(!OcioConfig::loadFile(dir.file("missing.ocio"), &error));
        QVERIFY2(error.find("missing.ocio") != std::string::npos, error.c_str());

        OcioConfigSlot slot;
        QVERIFY2(slot.current(), slot.startupError().c_str());
        const auto before = slot.current();
        const std::string loadError = slot.load(dir.file("broken.ocio"));
        QVERIFY(!loadError.empty());
        QCOMPARE(slot.current(), before);
        QCOMPARE(slot.load(writeLutConfig(dir)), std::string());
        QCOMPARE(slot.current()->displays(), std::vector<std::string>{"LutDisplay"});

        qputenv("OCIO", QByteArray::fromStdString(dir.file("config.ocio")));
        auto fromEnv = OcioConfig::startup(&error);
        qunsetenv("OCIO");
        QVERIFY2(fromEnv && fromEnv->displays() == std::vector<std::string>{"LutDisplay"}, error.c_str());
    }

    void unknownViewIsAnErrorNotACrash()
    {
        std::string error;
        QVERIFY(!m_builtin->displayProcessor("sRGB", "Filmic", "", &error));
        QVERIFY2(error.find("Filmic") != std::string::npos && error.find("Standard") != std::string::npos, error.c_str());
        QVERIFY(!m_builtin->displayProcessor("Rec.2020", "Standard", "", &error));
        QVERIFY2(error.find("Rec.2020") != std::string::npos, error.c_str());
        QVERIFY(!m_builtin->displayProcessor("sRGB", "Standard", "Bleach", &error));
        QVERIFY2(error.find("Bleach") != std::string::npos, error.c_str());
    }

    void gpuMatchesCpuProcessor_data()
    {
        QTest::addColumn<QString>("config");
        QTest::addColumn<QString>("display");
        QTest::addColumn<QString>("view");
        QTest::addColumn<QString>("look");
        QTest::addColumn<float>("exposure");
        QTest::addColumn<float>("gamma");
        QTest::newRow("sRGB Standard") << "" << "sRGB" << "Standard" << "" << 0.0f << 1.0f;
        QTest::newRow("sRGB Standard EV 1.5") << "" << "sRGB" << "Standard" << "" << 1.5f << 1.0f;
        QTest::newRow("sRGB Standard EV -2 gamma 1.6") << "" << "sRGB" << "Standard" << "" << -2.0f << 1.6f;
        QTest::newRow("sRGB Standard Brighter") << "" << "sRGB" << "Standard" << "Brighter" << 0.0f << 1.0f;
        QTest::newRow("Display P3 Standard") << "" << "Display P3" << "Standard" << "" << 0.5f << 1.0f;
        QTest::newRow("sRGB Raw") << "" << "sRGB" << "Raw" << "" << 0.0f << 1.0f;
        QTest::newRow("LUT config") << "lut" << "LutDisplay" << "Lut" << "" << 0.0f << 1.0f;
        QTest::newRow("LUT config EV -3") << "lut" << "LutDisplay" << "Lut" << "" << -3.0f << 1.0f;
    }
    void gpuMatchesCpuProcessor()
    {
        QFETCH(QString, config);
        QFETCH(QString, display);
        QFETCH(QString, view);
        QFETCH(QString, look);
        QFETCH(float, exposure);
        QFETCH(float, gamma);
        test::TempDir dir;
        std::shared_ptr<const OcioConfig> cfg = m_builtin;
        std::string error;
        if (config == "lut") {
            cfg = OcioConfig::loadFile(writeLutConfig(dir), &error);
            QVERIFY2(cfg, error.c_str());
        }
        auto context = test::requireContext();
        {
            ShaderLibrary shaders;
            DisplayPass pass(shaders);
            pass.setOcioConfig(cfg);
            DisplaySettings s;
            s.encoding = DisplayEncoding::Ocio;
            s.ocioDisplay = display.toStdString();
            s.ocioView = view.toStdString();
            s.ocioLook = look.toStdString();
            s.exposureEV = exposure;
            s.ocioGamma = gamma;
            QCOMPARE(pass.prepare(s), std::string());
            if (config == "lut") {
                // The LUTs really reach the GPU as textures (1D shape + 3D mix), not baked into code.
                auto transform = OcioGpuTransform::create(*cfg, s.ocioDisplay, s.ocioView, s.ocioLook, &error);
                QVERIFY2(transform && transform->textureCount() >= 2, error.c_str());
            }
            const auto image = test::makeRampImage(512);
            gl::Texture texture = test::uploadRgba32f(image.width, image.height, image.texels.data());
            ColourTarget target(image.width, image.height, GL_RGBA32F);
            pass.draw(texture.id(), target.fbo.id(), image.width, image.height, s);
            QVERIFY2(pass.lastError().empty(), pass.lastError().c_str());
            const auto gpu = target.texels();
            const auto cpu = cpuDisplay(*cfg, image, s, &error);
            QVERIFY2(error.empty(), error.c_str());
            const Difference d = difference(gpu, cpu);
            qInfo("%s / %s look '%s' EV %g gamma %g: max |GPU - CPU| = %g at texel %zu (%g %g %g vs %g %g %g)",
                  qPrintable(display), qPrintable(view), qPrintable(look), exposure, gamma, d.max, d.worst,
                  gpu[d.worst].r, gpu[d.worst].g, gpu[d.worst].b, cpu[d.worst * 3], cpu[d.worst * 3 + 1],
                  cpu[d.worst * 3 + 2]);
            QVERIFY(d.max <= kOcioTolerance);
            // Not a constant image: the ramp row spans the output range.
            QVERIFY(gpu[0].g < 0.05f && gpu[511].g > 0.95f);

            // A slider move is a uniform: the same program, new values.
            const size_t programs = pass.ocioProgramCount();
            s.exposureEV = exposure + 1.0f;
            s.ocioGamma = gamma * 1.1f;
            pass.draw(texture.id(), target.fbo.id(), image.width, image.height, s);
            QCOMPARE(pass.ocioProgramCount(), programs);
            const Difference moved = difference(target.texels(), cpuDisplay(*cfg, image, s, &error));
            QVERIFY2(moved.max <= kOcioTolerance, qPrintable(QString::number(moved.max)));
        }
    }

    void ocioSrgbViewEqualsBuiltInEncoding()
    {
        // The shipped sRGB / Standard view is the IEC curve, so on [0, 1] it equals the built-in Linear
        // tonemapper + sRGB encoding.
        auto context = test::requireContext();
        ShaderLibrary shaders;
        DisplayPass pass(shaders);
        pass.setOcioConfig(m_builtin);
        std::vector<glm::vec4> texels;
        for (int i = 0; i < 256; ++i)
            texels.emplace_back(float(i) / 255.0f, 0.5f * float(i) / 255.0f, 0.001f * float(i), 1.0f);
        gl::Texture texture = test::uploadRgba32f(256, 1, texels.data());
        ColourTarget target(256, 1, GL_RGBA32F);
        DisplaySettings s;
        s.encoding = DisplayEncoding::Ocio;
        s.ocioDisplay = "sRGB";
        s.ocioView = "Standard";
        pass.draw(texture.id(), target.fbo.id(), 256, 1, s);
        const auto pixels = target.texels();
        for (int i = 0; i < 256; ++i)
            for (int c = 0; c < 3; ++c)
                QVERIFY2(std::abs(pixels[size_t(i)][c] - tonemap::encodeSrgb(texels[size_t(i)][c])) <= kOcioTolerance,
                         qPrintable(QString("%1 %2: %3").arg(i).arg(c).arg(pixels[size_t(i)][c])));
    }

    void badOcioSettingsFallBackAndReport()
    {
        auto context = test::requireContext();
        ShaderLibrary shaders;
        DisplayPass pass(shaders);
        pass.setOcioConfig(m_builtin);
        DisplaySettings s;
        s.encoding = DisplayEncoding::Ocio;
        s.ocioDisplay = "sRGB";
        s.ocioView = "Filmic";
        s.tonemapper = Tonemapper::Reinhard;
        const std::string error = pass.prepare(s);
        QVERIFY2(error.find("Filmic") != std::string::npos, error.c_str());
        const glm::vec4 texel(1.0f, 1.0f, 1.0f, 1.0f);
        gl::Texture texture = test::uploadRgba32f(1, 1, &texel);
        ColourTarget target(1, 1, GL_RGBA32F);
        pass.draw(texture.id(), target.fbo.id(), 1, 1, s);
        QVERIFY(pass.lastError().find("Filmic") != std::string::npos);
        // Shown with the pane's tonemapper and sRGB instead of going black.
        QVERIFY(std::abs(target.texels()[0].r - tonemap::encodeSrgb(0.5f)) <= 1e-4f);
    }
};

QTEST_GUILESS_MAIN(OcioTest)
#include "test_ocio.moc"
