// The CPU box reduction the bake applies to wide HDRIs before upload: for power-of-two sizes it must
// equal the 2x2 box mip chain exactly (up to float rounding), and every source pixel counts once.
#include "image/box_downsample.h"

#include <QTest>

using namespace lookbench;

namespace {

HdrImage pattern(int w, int h)
{
    return makeHdrImage(w, h, [](int x, int y) {
        return glm::vec3(float((x * 7 + y * 13) % 17), float(x), 1e5f * float((x ^ y) & 1));
    });
}

// One 2x2 box level, written independently of the code under test.
HdrImage halve(const HdrImage& in)
{
    HdrImage out;
    out.width = in.width / 2;
    out.height = in.height / 2;
    out.pixels.resize(size_t(out.width) * out.height);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            out.at(x, y) = 0.25f * (in.at(2 * x, 2 * y) + in.at(2 * x + 1, 2 * y) + in.at(2 * x, 2 * y + 1) +
                                    in.at(2 * x + 1, 2 * y + 1));
    return out;
}

glm::dvec3 sum(const HdrImage& image)
{
    glm::dvec3 s(0.0);
    for (const auto& p : image.pixels)
        s += glm::dvec3(p);
    return s;
}

} // namespace

class BoxDownsampleTest : public QObject {
    Q_OBJECT
private slots:
    void powerOfTwoEqualsTheMipChain()
    {
        const HdrImage source = pattern(64, 32);
        HdrImage chain = source;
        for (int levels = 1; levels <= 4; ++levels) {
            chain = halve(chain);
            const HdrImage reduced = boxDownsample(source, levels);
            QCOMPARE(reduced.width, chain.width);
            QCOMPARE(reduced.height, chain.height);
            for (size_t i = 0; i < chain.pixels.size(); ++i)
                for (int c = 0; c < 3; ++c) // float sums in another order: relative 1e-6
                    QVERIFY2(std::abs(reduced.pixels[i][c] - chain.pixels[i][c]) <= 1e-6f * (1.0f + std::abs(chain.pixels[i][c])),
                             qPrintable(QString("level %1 texel %2").arg(levels).arg(i)));
        }
    }

    // 5x3 by one level is 2x1: columns {0,1} and {2,3,4}, all three rows; the total is kept once
    // each cell is weighted by the pixels it covers.
    void oddSizesCoverEveryPixelOnce()
    {
        const HdrImage source = pattern(5, 3);
        const HdrImage r = boxDownsample(source, 1);
        QCOMPARE(r.width, 2);
        QCOMPARE(r.height, 1);
        glm::dvec3 left(0.0), right(0.0);
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 5; ++x)
                (x < 2 ? left : right) += glm::dvec3(source.at(x, y));
        for (int c = 0; c < 3; ++c) {
            QVERIFY(std::abs(r.at(0, 0)[c] - left[c] / 6.0) <= 1e-6 * (1.0 + left[c]));
            QVERIFY(std::abs(r.at(1, 0)[c] - right[c] / 9.0) <= 1e-6 * (1.0 + right[c]));
        }
    }

    void beyondOnePixelGivesTheMean()
    {
        const HdrImage source = pattern(16, 8);
        const HdrImage r = boxDownsample(source, 10);
        QCOMPARE(r.width, 1);
        QCOMPARE(r.height, 1);
        const glm::dvec3 mean = sum(source) / double(source.pixels.size());
        for (int c = 0; c < 3; ++c)
            QVERIFY(std::abs(r.at(0, 0)[c] - mean[c]) <= 1e-6 * (1.0 + mean[c]));
    }

    void zeroLevelsAndOnePixelAreCopies()
    {
        const HdrImage source = pattern(3, 2);
        const HdrImage same = boxDownsample(source, 0);
        QCOMPARE(same.width, 3);
        QVERIFY(same.pixels == source.pixels);
        const HdrImage one = boxDownsample(pattern(1, 1), 3);
        QCOMPARE(one.width, 1);
        QCOMPARE(one.height, 1);
        QVERIFY(one.pixels == pattern(1, 1).pixels);
    }
};

QTEST_APPLESS_MAIN(BoxDownsampleTest)
#include "test_box_downsample.moc"
