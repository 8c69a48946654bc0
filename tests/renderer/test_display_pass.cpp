// The GPU display pass against the CPU reference (renderer/math/tonemap.cpp), texel by texel.
#include "display/display_pass.h"
#include "math/tonemap.h"
#include "renderer/test_display_images.h"
#include "support/headless_renderer.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using lookbench::test::ColourTarget;

namespace {
// The GPU evaluates the same float formulas, but llvmpipe's pow/exp2/log2 are approximations of a few
// ulp and the GLSL constants round like the C++ ones; 1e-3 is well above that and well below a visible
// step (1 / 255 = 3.9e-3).
constexpr float kGpuTolerance = 1e-3f;

struct Comparison {
    float maxError = 0.0f;
    int worstX = 0, worstY = 0;
    glm::vec3 got{0.0f}, expected{0.0f};
    bool allFiniteInRange = true;
};

Comparison compare(const std::vector<glm::vec4>& pixels, const test::RampImage& image, int x0, int x1,
                   const DisplaySettings& s)
{
    Comparison c;
    for (int y = 0; y < image.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const glm::vec3 got(pixels[size_t(y) * size_t(image.width) + size_t(x)]);
            const glm::vec3 expected = tonemap::displayPixel(image.at(x, y), s);
            for (int ch = 0; ch < 3; ++ch) {
                if (!std::isfinite(got[ch]) || got[ch] < 0.0f || got[ch] > 1.0f)
                    c.allFiniteInRange = false;
                const float e = std::isfinite(got[ch]) ? std::abs(got[ch] - expected[ch]) : 1e30f;
                if (e > c.maxError) {
                    c.maxError = e;
                    c.worstX = x;
                    c.worstY = y;
                    c.got = got;
                    c.expected = expected;
                }
            }
        }
    return c;
}

QString describe(const Comparison& c, const DisplaySettings& s)
{
    return QString("%1 EV %2: max error %3 at (%4, %5): got (%6 %7 %8) expected (%9 %10 %11)")
        .arg(QString::fromUtf8(tonemapperName(s.tonemapper).data()))
        .arg(s.exposureEV)
        .arg(c.maxError)
        .arg(c.worstX)
        .arg(c.worstY)
        .arg(c.got.r).arg(c.got.g).arg(c.got.b)
        .arg(c.expected.r).arg(c.expected.g).arg(c.expected.b);
}
} // namespace

class DisplayPassTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<ShaderLibrary> m_shaders;
    std::unique_ptr<DisplayPass> m_pass;
    test::RampImage m_image;
    gl::Texture m_texture;

private slots:
    void initTestCase()
    {
        m_context = test::requireContext();
        m_shaders = std::make_unique<ShaderLibrary>();
        m_pass = std::make_unique<DisplayPass>(*m_shaders);
        m_image = test::makeRampImage(512);
        m_texture = test::uploadRgba32f(m_image.width, m_image.height, m_image.texels.data());
    }
    void cleanupTestCase()
    {
        m_texture.reset();
        m_pass.reset();
        m_shaders.reset();
        m_context.reset();
    }

    void everyTonemapperMatchesCpuReference_data()
    {
        QTest::addColumn<int>("tonemapper");
        QTest::addColumn<float>("exposure");
        QTest::addColumn<bool>("encode");
        for (Tonemapper t : allTonemappers())
            for (float ev : {0.0f, 2.5f})
                for (bool encode : {false, true}) {
                    const QByteArray name = QByteArray(tonemapperName(t).data()) + " EV " + QByteArray::number(ev) +
                                            (encode ? " sRGB" : " linear");
                    QTest::newRow(name.constData()) << int(t) << ev << encode;
                }
    }
    void everyTonemapperMatchesCpuReference()
    {
        QFETCH(int, tonemapper);
        QFETCH(float, exposure);
        QFETCH(bool, encode);
        DisplaySettings s;
        s.tonemapper = Tonemapper(tonemapper);
        s.exposureEV = exposure;
        s.encode = encode;
        s.whitePoint = 6.0f;
        ColourTarget target(m_image.width, m_image.height, GL_RGBA32F);
        target.clear(glm::vec4(-1.0f));
        m_pass->draw(m_texture.id(), target.fbo.id(), target.width, target.height, s);
        QVERIFY2(m_pass->lastError().empty(), m_pass->lastError().c_str());
        const Comparison c = compare(target.texels(), m_image, 0, m_image.width, s);
        qInfo("%s", qPrintable(describe(c, s)));
        QVERIFY2(c.allFiniteInRange, qPrintable(describe(c, s)));
        QVERIFY2(c.maxError <= kGpuTolerance, qPrintable(describe(c, s)));
    }

    // The GPU's sRGB curve is a polynomial in x^(1/4) (shaders/display/encoding.glsl), held here to
    // the exact IEC 61966-2-1 curve evaluated in double precision: the fit is within 1.5e-6, float
    // evaluation adds a few 1e-7, so 2.5e-6 (pow() was within 2e-7; a degree-5 fit, 7e-6, fails).
    // The output must also never decrease as the input grows.
    void srgbEncodingFollowsTheExactCurve()
    {
        constexpr int n = 4096;
        constexpr double kTolerance = 2.5e-6;
        const auto exact = [](double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055; };
        std::vector<glm::vec4> ramp(n);
        for (int i = 0; i < n; ++i) {
            const float v = float(i) / float(n - 1);
            // Uniform over [0, 1]; dense in the darks; straddling the linear toe's end.
            ramp[size_t(i)] = glm::vec4(v, v * v * v, 0.0031308f * (0.5f + v), 1.0f);
        }
        const gl::Texture texture = test::uploadRgba32f(n, 1, ramp.data());
        DisplaySettings s;
        s.tonemapper = Tonemapper::Linear;
        ColourTarget target(n, 1, GL_RGBA32F);
        m_pass->draw(texture.id(), target.fbo.id(), n, 1, s);
        const std::vector<glm::vec4> got = target.texels();
        double worst = 0.0;
        bool increasing = true;
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(double(got[size_t(i)][c]) - exact(double(ramp[size_t(i)][c]))));
                if (i > 0 && got[size_t(i)][c] < got[size_t(i) - 1][c])
                    increasing = false;
            }
        qInfo("sRGB encoding: max error %.3g against the exact curve", worst);
        QVERIFY2(worst <= kTolerance, qPrintable(QString::number(worst)));
        QVERIFY(increasing);
        QCOMPARE(got[size_t(n) - 1].r, 1.0f);
        QCOMPARE(got[0].r, 0.0f);
    }

    void gammaEncodingAndViews()
    {
        for (DisplayView view : {DisplayView::Image, DisplayView::FalseColour, DisplayView::Clipping}) {
            DisplaySettings s;
            s.tonemapper = Tonemapper::AcesHill;
            s.encoding = DisplayEncoding::Gamma;
            s.gamma = 1.8f;
            s.exposureEV = -1.0f;
            s.view = view;
            ColourTarget target(m_image.width, m_image.height, GL_RGBA32F);
            m_pass->draw(m_texture.id(), target.fbo.id(), target.width, target.height, s);
            const Comparison c = compare(target.texels(), m_image, 0, m_image.width, s);
            QVERIFY2(c.allFiniteInRange && c.maxError <= kGpuTolerance,
                     qPrintable(QString("view %1: ").arg(int(view)) + describe(c, s)));
        }
    }

    void publishedPointsOnTheGpu()
    {
        // A 4-texel image of the published inputs, through the linear (unencoded) output.
        const glm::vec4 texels[4] = {{0.18f, 0.18f, 0.18f, 1}, {1, 1, 1, 1}, {1.0f, 0.5f, 0.1f, 1}, {1, 1, 1, 1}};
        gl::Texture texture = test::uploadRgba32f(4, 1, texels);
        ColourTarget target(4, 1, GL_RGBA32F);
        DisplaySettings s;
        s.encode = false;
        s.tonemapper = Tonemapper::PbrNeutral;
        m_pass->draw(texture.id(), target.fbo.id(), 4, 1, s);
        auto p = target.texels();
        QVERIFY(std::abs(p[0].g - 0.14f) <= kGpuTolerance);
        QVERIFY(std::abs(p[1].g - 0.869091f) <= kGpuTolerance);
        QVERIFY(std::abs(p[2].r - 0.869091f) <= kGpuTolerance && std::abs(p[2].g - 0.422529f) <= kGpuTolerance &&
                std::abs(p[2].b - 0.065279f) <= kGpuTolerance);
        s.tonemapper = Tonemapper::Reinhard;
        m_pass->draw(texture.id(), target.fbo.id(), 4, 1, s);
        QVERIFY(std::abs(target.texels()[3].r - 0.5f) <= kGpuTolerance);
        s.tonemapper = Tonemapper::AcesNarkowicz;
        m_pass->draw(texture.id(), target.fbo.id(), 4, 1, s);
        QVERIFY(std::abs(target.texels()[3].r - 0.803797f) <= kGpuTolerance);
    }

    void wipeShowsTwoOperatorsFromOneTexture()
    {
        DisplaySettings left, right;
        left.tonemapper = Tonemapper::Reinhard;
        right.tonemapper = Tonemapper::AgX;
        right.exposureEV = 1.0f;
        // 0.3 of 512 = 153.6: columns 0..153 have centres left of the divider.
        const auto panes = wipePanes(left, right, 0.3f);
        ColourTarget target(m_image.width, m_image.height, GL_RGBA32F);
        target.clear(glm::vec4(-1.0f));
        m_pass->drawPanes(m_texture.id(), target.fbo.id(), target.width, target.height, panes);
        const auto pixels = target.texels();
        const Comparison l = compare(pixels, m_image, 0, 154, left);
        const Comparison r = compare(pixels, m_image, 154, m_image.width, right);
        QVERIFY2(l.allFiniteInRange && l.maxError <= kGpuTolerance, qPrintable(describe(l, left)));
        QVERIFY2(r.allFiniteInRange && r.maxError <= kGpuTolerance, qPrintable(describe(r, right)));
        // And the two really differ (the wipe is not one operator twice) at column 260, value 1.17.
        QVERIFY(std::abs(tonemap::displayPixel(m_image.at(260, 0), left).r -
                         tonemap::displayPixel(m_image.at(260, 0), right).r) > 0.01f);
    }

    void quadPanesCoverQuarters()
    {
        std::array<DisplaySettings, 4> s;
        s[0].tonemapper = Tonemapper::Linear;
        s[1].tonemapper = Tonemapper::Hable;
        s[2].tonemapper = Tonemapper::AcesHill;
        s[3].tonemapper = Tonemapper::PbrNeutral;
        // A 64 x 64 image of one value per quarter... of the same ramp value everywhere, so each quarter
        // must show its own operator's value of it.
        std::vector<glm::vec4> texels(64 * 64, glm::vec4(3.0f, 1.5f, 0.25f, 1.0f));
        gl::Texture texture = test::uploadRgba32f(64, 64, texels.data());
        ColourTarget target(64, 64, GL_RGBA32F);
        m_pass->drawPanes(texture.id(), target.fbo.id(), 64, 64, quadPanes(s));
        const auto pixels = target.texels();
        auto check = [&](int x, int y, const DisplaySettings& settings) {
            const glm::vec3 got(pixels[size_t(y) * 64 + size_t(x)]);
            const glm::vec3 want = tonemap::displayPixel({3.0f, 1.5f, 0.25f}, settings);
            return glm::all(glm::lessThanEqual(glm::abs(got - want), glm::vec3(kGpuTolerance)));
        };
        // Reading order top-left, top-right, bottom-left, bottom-right; y = 0 is the bottom row.
        QVERIFY(check(10, 50, s[0]) && check(31, 32, s[0]));
        QVERIFY(check(50, 50, s[1]) && check(32, 32, s[1]));
        QVERIFY(check(10, 10, s[2]) && check(31, 31, s[2]));
        QVERIFY(check(50, 10, s[3]) && check(32, 31, s[3]));
    }

    void slidersCompileNothing()
    {
        DisplaySettings s;
        s.tonemapper = Tonemapper::ReinhardExtended;
        ColourTarget target(16, 16, GL_RGBA32F);
        m_pass->draw(m_texture.id(), target.fbo.id(), 16, 16, s);
        const size_t programs = m_shaders->compiledProgramCount();
        for (float ev = -4.0f; ev <= 4.0f; ev += 0.5f) {
            s.exposureEV = ev;
            s.whitePoint = 2.0f + ev * 0.1f;
            s.gamma = 1.5f;
            s.encoding = ev > 0 ? DisplayEncoding::Gamma : DisplayEncoding::Srgb;
            s.view = ev > 2 ? DisplayView::Clipping : DisplayView::Image;
            m_pass->draw(m_texture.id(), target.fbo.id(), 16, 16, s);
        }
        QCOMPARE(m_shaders->compiledProgramCount(), programs);
        QVERIFY(m_shaders->anyProgramDefines("TONEMAP_REINHARD_EXTENDED"));
    }

    void missingTextureIsReported()
    {
        ColourTarget target(4, 4, GL_RGBA32F);
        target.clear(glm::vec4(0.25f));
        m_pass->draw(0, target.fbo.id(), 4, 4, DisplaySettings{});
        QVERIFY(m_pass->lastError().find("no HDR texture") != std::string::npos);
        QCOMPARE(target.texels()[0], glm::vec4(0.25f)); // nothing drawn
        // A multisampled texture is not read as if it were a 2D one.
        gl::Texture multisampled = gl::createTexture(GL_TEXTURE_2D_MULTISAMPLE);
        glTextureStorage2DMultisample(multisampled.id(), 4, GL_RGBA16F, 4, 4, GL_TRUE);
        m_pass->draw(multisampled.id(), target.fbo.id(), 4, 4, DisplaySettings{});
        QVERIFY(m_pass->lastError().find("not a 2D texture") != std::string::npos);
        QCOMPARE(target.texels()[0], glm::vec4(0.25f));
    }

    void stretchedToALargerTarget()
    {
        // Bilinear upscaling of a constant image is the constant: the pass samples the whole texture.
        std::vector<glm::vec4> texels(8 * 4, glm::vec4(0.5f, 0.25f, 2.0f, 1.0f));
        gl::Texture texture = test::uploadRgba32f(8, 4, texels.data());
        ColourTarget target(40, 30, GL_RGBA32F);
        DisplaySettings s;
        s.tonemapper = Tonemapper::Hable;
        m_pass->draw(texture.id(), target.fbo.id(), 40, 30, s);
        const glm::vec3 want = tonemap::displayPixel({0.5f, 0.25f, 2.0f}, s);
        for (const glm::vec4& p : target.texels())
            QVERIFY(glm::all(glm::lessThanEqual(glm::abs(glm::vec3(p) - want), glm::vec3(kGpuTolerance))));
    }
};

QTEST_GUILESS_MAIN(DisplayPassTest)
#include "test_display_pass.moc"
