// The CPU tonemap reference against published values and the properties every operator must have.
#include "core/display_settings.h"
#include "math/tonemap.h"

#include "support/test_support.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace lookbench;
using lookbench::test::near;
namespace tmo = lookbench::tonemap;

namespace {
// Published reference values are given to 6 decimals.
constexpr float kPublishedTolerance = 1e-6f;

QByteArray show(glm::vec3 v) { return QByteArray::number(v.r, 'g', 9) + " " + QByteArray::number(v.g, 'g', 9) + " " + QByteArray::number(v.b, 'g', 9); }
} // namespace

class TonemapReferenceTest : public QObject {
    Q_OBJECT
private slots:
    void pbrNeutralMatchesKhronosPoints()
    {
        QVERIFY2(near(tmo::pbrNeutral(glm::vec3(0.18f)), glm::vec3(0.14f), kPublishedTolerance),
                 show(tmo::pbrNeutral(glm::vec3(0.18f))));
        QVERIFY2(near(tmo::pbrNeutral(glm::vec3(1.0f)), glm::vec3(0.869091f), kPublishedTolerance),
                 show(tmo::pbrNeutral(glm::vec3(1.0f))));
        const glm::vec3 c = tmo::pbrNeutral({1.0f, 0.5f, 0.1f});
        QVERIFY2(near(c, {0.869091f, 0.422529f, 0.065279f}, kPublishedTolerance), show(c));
    }
    void simpleOperatorsAtOne()
    {
        QCOMPARE(tmo::reinhard(glm::vec3(1.0f)).g, 0.5f);
        QVERIFY2(std::abs(tmo::acesNarkowicz(glm::vec3(1.0f)).r - 0.803797f) <= kPublishedTolerance,
                 show(tmo::acesNarkowicz(glm::vec3(1.0f))));
        // The pre-exposed variant is the plain curve at 0.6 x, nothing else.
        QCOMPARE(tmo::acesNarkowiczPreExposed(glm::vec3(1.0f)).r, tmo::acesNarkowicz(glm::vec3(0.6f)).r);
        QCOMPARE(tmo::linearClamp({0.25f, 2.0f, -1.0f}), glm::vec3(0.25f, 1.0f, 0.0f));
    }
    void whitePointsMapToOne()
    {
        // One rounding step of float arithmetic in each formula.
        QVERIFY(std::abs(tmo::reinhardExtended(glm::vec3(4.0f), 4.0f).r - 1.0f) <= 1e-6f);
        QVERIFY(std::abs(tmo::reinhardExtended(glm::vec3(2.0f), 4.0f).r - 2.0f * (1.0f + 2.0f / 16.0f) / 3.0f) <= 1e-6f);
        QVERIFY(std::abs(tmo::hable(glm::vec3(tmo::kHableWhitePoint)).r - 1.0f) <= 1e-6f);
        QCOMPARE(tmo::hable(glm::vec3(0.0f)).r, 0.0f);
    }
    void agxKeepsMiddleGrey()
    {
        // Eary Chow's curve puts 0.18 at the pivot, whose encoded value 0.48943708957 is 0.18^(1/2.4);
        // the inset/outset rows sum to 1, so grey 0.18 comes back as 0.18 up to float rounding of the
        // 9-digit constants (1e-4).
        const glm::vec3 g = tmo::agx(glm::vec3(0.18f));
        QVERIFY2(near(g, glm::vec3(0.18f), 1e-4f), show(g));
        // Black stays black, very bright goes to white (the curve reaches 1 at +6.5 stops).
        QVERIFY2(near(tmo::agx(glm::vec3(0.0f)), glm::vec3(0.0f), 1e-4f), show(tmo::agx(glm::vec3(0.0f))));
        QVERIFY2(near(tmo::agx(glm::vec3(0.18f * 128.0f)), glm::vec3(1.0f), 1e-3f), show(tmo::agx(glm::vec3(23.04f))));
    }
    void acesHillKeepsGreyNeutral()
    {
        // Both matrices have unit row sums, so a grey input stays grey (to the 5-digit tables' 1e-5).
        for (float x : {0.01f, 0.18f, 1.0f, 4.0f}) {
            const glm::vec3 v = tmo::acesHill(glm::vec3(x));
            QVERIFY2(std::abs(v.r - v.g) <= 1e-4f && std::abs(v.g - v.b) <= 1e-4f, show(v));
        }
    }
    void everyOperatorIsMonotonicOnGreyAndBounded()
    {
        for (Tonemapper t : allTonemappers()) {
            float previous = -1.0f;
            for (int i = 0; i <= 800; ++i) {
                const float x = std::pow(10.0f, -4.0f + 8.0f * float(i) / 800.0f); // 1e-4 .. 1e4
                const float y = tmo::apply(t, tmo::guardInput(glm::vec3(x)), 4.0f).g;
                QVERIFY2(y >= previous - 1e-6f && y >= 0.0f && y <= 1.0f,
                         qPrintable(QString("%1 at %2: %3 after %4").arg(QString::fromUtf8(tonemapperName(t).data())).arg(x).arg(y).arg(previous)));
                previous = y;
            }
            QVERIFY2(previous > 0.99f, qPrintable(QString::fromUtf8(tonemapperName(t).data())));
        }
    }
    void badInputsGiveFiniteOutputInRange()
    {
        const float inf = std::numeric_limits<float>::infinity();
        const float nan = std::numeric_limits<float>::quiet_NaN();
        const glm::vec3 inputs[] = {{nan, nan, nan}, {inf, inf, inf}, {-inf, -inf, -inf}, {-1.0f, 0.5f, 2.0f},
                                    {1e30f, 1e30f, 1e30f}, {nan, 1.0f, inf}, {1e30f, 0.0f, -1e30f}};
        for (Tonemapper t : allTonemappers())
            for (const glm::vec3& in : inputs)
                for (float ev : {0.0f, 10.0f, -10.0f}) {
                    DisplaySettings s;
                    s.tonemapper = t;
                    s.exposureEV = ev;
                    for (DisplayEncoding e : {DisplayEncoding::Srgb, DisplayEncoding::Gamma}) {
                        s.encoding = e;
                        const glm::vec3 out = tmo::displayPixel(in, s);
                        for (int c = 0; c < 3; ++c)
                            QVERIFY2(std::isfinite(out[c]) && out[c] >= 0.0f && out[c] <= 1.0f,
                                     qPrintable(QString::fromUtf8(tonemapperName(t).data()) + " " + show(in) + " -> " + show(out)));
                    }
                }
        QCOMPARE(tmo::guardInput({nan, -inf, inf}), glm::vec3(0.0f, 0.0f, tmo::kMaxTonemapInput));
        // +Inf is white, like any very bright pixel, not black.
        QVERIFY(tmo::reinhard(tmo::guardInput(glm::vec3(inf))).r > 0.9999f);
    }
    void encodings()
    {
        QCOMPARE(tmo::encodeSrgb(0.0f), 0.0f);
        QVERIFY(std::abs(tmo::encodeSrgb(1.0f) - 1.0f) <= 1e-6f);
        QVERIFY(std::abs(tmo::encodeSrgb(0.18f) - 0.461356f) <= 1e-5f); // IEC 61966-2-1 at 0.18
        QVERIFY(std::abs(tmo::encodeSrgb(0.002f) - 0.02584f) <= 1e-6f); // the linear segment, 12.92 x
        QVERIFY(std::abs(tmo::encodeGamma(0.25f, 2.0f) - 0.5f) <= 1e-6f);
        QCOMPARE(tmo::encodeGamma(0.25f, 1.0f), 0.25f);
        QCOMPARE(tmo::encodeGamma(0.25f, 9.0f), tmo::encodeGamma(0.25f, 2.2f)); // clamped to the 2.2 maximum
    }
    void exposureAndEncodeFlag()
    {
        DisplaySettings s;
        s.tonemapper = Tonemapper::Reinhard;
        s.exposureEV = 1.0f;
        s.encode = false;
        QCOMPARE(tmo::displayPixel(glm::vec3(0.5f), s).r, 0.5f); // 0.5 * 2^1 = 1 -> 1 / 2
        s.encode = true;
        QVERIFY(std::abs(tmo::displayPixel(glm::vec3(0.5f), s).r - tmo::encodeSrgb(0.5f)) <= 1e-7f);
    }
    void falseColourBandsAndClipping()
    {
        QCOMPARE(tmo::falseColourStop(glm::vec3(0.18f)), 0);
        QCOMPARE(tmo::falseColourStop(glm::vec3(0.36f)), 1);
        QCOMPARE(tmo::falseColourStop(glm::vec3(0.18f / 8.0f)), -3);
        QCOMPARE(tmo::falseColourStop(glm::vec3(1e6f)), tmo::kFalseColourStops);
        QCOMPARE(tmo::falseColourStop(glm::vec3(0.0f)), -tmo::kFalseColourStops);
        QCOMPARE(tmo::falseColourStop(glm::vec3(std::numeric_limits<float>::quiet_NaN())), -tmo::kFalseColourStops);
        DisplaySettings s;
        s.view = DisplayView::FalseColour;
        QCOMPARE(tmo::displayPixel(glm::vec3(0.18f), s), tmo::falseColourPalette(0));
        s.view = DisplayView::Clipping;
        s.tonemapper = Tonemapper::Linear;
        QCOMPARE(tmo::displayPixel({2.0f, 0.1f, 0.1f}, s), tmo::kClippedHighColour);
        QCOMPARE(tmo::displayPixel(glm::vec3(0.0f), s), tmo::kClippedLowColour);
        QCOMPARE(tmo::displayPixel(glm::vec3(0.18f), s).r, tmo::encodeSrgb(0.18f));
    }
    void namesRoundTrip()
    {
        for (Tonemapper t : allTonemappers())
            QCOMPARE(tonemapperFromName(tonemapperName(t)), std::optional<Tonemapper>(t));
        QCOMPARE(tonemapperFromName("pbr-neutral"), std::optional<Tonemapper>(Tonemapper::PbrNeutral));
        QVERIFY(!tonemapperFromName("filmic"));
        QCOMPARE(allTonemappers().size(), size_t(9));
    }
};

QTEST_GUILESS_MAIN(TonemapReferenceTest)
#include "test_tonemap.moc"
