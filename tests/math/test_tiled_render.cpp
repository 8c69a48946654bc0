// The plain part of tiled rendering (render/tiled_render.h), without GL: tiles cover the image once,
// a tile's off-centre frustum puts every point where the full view puts it (in the full image's
// pixels), the box reduction averages, and alpha from the two backgrounds recovers coverage.
#include "render/tiled_render.h"
#include "scene/camera.h"

#include <QTest>

#include <random>

using namespace lookbench;
using namespace lookbench::render;

namespace {
// Where a world point lands in a width x height frame drawn with `projection`, in pixels from the
// top-left (GL's viewport transform, rows flipped as image files store them).
glm::dvec2 pixelOf(const glm::mat4& projection, const glm::mat4& view, glm::vec3 world, int width, int height)
{
    const glm::vec4 clip = projection * view * glm::vec4(world, 1.0f);
    const glm::dvec2 ndc(double(clip.x) / double(clip.w), double(clip.y) / double(clip.w));
    return {(ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height};
}
} // namespace

class TiledRenderTest : public QObject {
    Q_OBJECT
private slots:
    void tilesCoverTheImageExactlyOnce()
    {
        for (const auto& [w, h, side] : {std::tuple{4096, 4096, 1024}, std::tuple{1000, 333, 256},
                                        std::tuple{7, 5, 3}, std::tuple{8192, 20, 16384}}) {
            const auto tiles = planTiles(w, h, side);
            std::vector<int> hits(size_t(w) * size_t(h), 0);
            for (const TileRect& t : tiles) {
                QVERIFY(t.width >= 1 && t.height >= 1 && t.width <= std::max(2, side & ~1));
                QCOMPARE(t.x % 2, 0); // quads of fragment derivatives line up with the untiled frame's
                QCOMPARE(t.y % 2, 0);
                for (int y = t.y; y < t.y + t.height; ++y)
                    for (int x = t.x; x < t.x + t.width; ++x)
                        ++hits[size_t(y) * size_t(w) + size_t(x)];
            }
            QVERIFY(std::all_of(hits.begin(), hits.end(), [](int n) { return n == 1; }));
        }
        QCOMPARE(planTiles(4096, 4096, 1024).size(), size_t(16));
        QVERIFY(planTiles(0, 10, 64).empty());
    }

    void aTilesFrustumPutsPointsWhereTheFullViewDoes()
    {
        Camera camera;
        camera.yawDegrees = 30.0f;
        camera.pitchDegrees = 20.0f;
        const int w = 1920, h = 1080;
        const glm::mat4 view = viewMatrix(camera);
        const glm::mat4 full = windowedProjection(camera, ViewWindow{}, w, h);
        std::mt19937 random(19);
        std::uniform_real_distribution<float> coordinate(-1.5f, 1.5f);
        double worst = 0.0;
        for (const TileRect& tile : planTiles(w, h, 512)) {
            const glm::mat4 part = windowedProjection(camera, tileWindow(tile, w, h), tile.width, tile.height);
            for (int i = 0; i < 50; ++i) {
                const glm::vec3 p(coordinate(random), coordinate(random), coordinate(random));
                const glm::dvec2 whole = pixelOf(full, view, p, w, h);
                const glm::dvec2 inTile = pixelOf(part, view, p, tile.width, tile.height) + glm::dvec2(tile.x, tile.y);
                worst = std::max(worst, glm::length(whole - inTile));
            }
            // Depth is untouched: the crop only scales and shifts x and y.
            const glm::vec4 a = full * view * glm::vec4(0.3f, 0.2f, 0.1f, 1.0f);
            const glm::vec4 b = part * view * glm::vec4(0.3f, 0.2f, 0.1f, 1.0f);
            QVERIFY(std::abs(a.z / a.w - b.z / b.w) < 1e-6f);
        }
        qInfo("worst distance between a point's pixel in the full view and in its tile: %.2e px", worst);
        // Float matrices at 1920 px: a few thousandths of a pixel, far below a sample's spacing.
        QVERIFY(worst < 5e-3);
        // The whole-view window changes nothing.
        QCOMPARE(windowedProjection(camera, ViewWindow{}, w, h), projectionMatrix(camera, float(w) / float(h)));
        const glm::mat4 wholeAsTile = windowedProjection(camera, tileWindow({0, 0, w, h}, w, h), w, h);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                QVERIFY(std::abs(wholeAsTile[c][r] - full[c][r]) < 1e-6f);
    }

    // A band of a tile (the reference's rows under a frame budget, drawn while a tiled export has
    // set its window) is the same pixels as the band of the whole image it covers.
    void aWindowOfAWindowIsTheSameWindowOfTheView()
    {
        const int w = 1920, h = 1080;
        const TileRect tile{512, 256, 512, 256};
        const ViewWindow outer = tileWindow(tile, w, h);
        const ViewWindow band = tileWindow({0, 64, tile.width, 32}, tile.width, tile.height);
        const ViewWindow composed = subWindow(outer, band);
        const ViewWindow direct = tileWindow({tile.x, tile.y + 64, tile.width, 32}, w, h);
        QVERIFY(glm::all(glm::lessThan(glm::abs(composed.ndcMin - direct.ndcMin), glm::vec2(1e-6f))));
        QVERIFY(glm::all(glm::lessThan(glm::abs(composed.ndcMax - direct.ndcMax), glm::vec2(1e-6f))));
        QCOMPARE(composed.fullAspect, direct.fullAspect);
        QCOMPARE(subWindow(ViewWindow{}, band), band); // within the whole view: the band itself
    }

    void outputTilesFitTheLimitAfterSupersampling()
    {
        QCOMPARE(outputTileSide(16384, 1024, 1), 1024);
        QCOMPARE(outputTileSide(16384, 1024, 3), 340); // 1020 render pixels, even
        QCOMPARE(outputTileSide(512, 1024, 4), 128);
        QVERIFY(outputTileSide(2, 1024, 4) >= 2);
    }

    void boxReduceAveragesBlocks()
    {
        std::vector<glm::vec4> px(6 * 4);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 6; ++x)
                px[size_t(y) * 6 + size_t(x)] = glm::vec4(float(x), float(y), 1.0f, (x + y) % 2 ? 1.0f : 0.0f);
        const auto out = boxReduce(px, 6, 4, 2);
        QCOMPARE(out.size(), size_t(6));
        QCOMPARE(out[0], glm::vec4(0.5f, 0.5f, 1.0f, 0.5f));
        QCOMPARE(out[5], glm::vec4(4.5f, 2.5f, 1.0f, 0.5f));
        QCOMPARE(boxReduce(px, 6, 4, 1), px);
    }

    void coverageComesBackFromTheTwoBackgrounds()
    {
        // a * C over black, a * C + (1 - a) over white, for coverages 0..1 and HDR colours.
        const std::vector<std::pair<glm::vec3, float>> cases = {
            {{0.2f, 0.5f, 3.0f}, 1.0f}, {{0.2f, 0.5f, 3.0f}, 0.25f}, {{10.0f, 0.0f, 0.1f}, 0.5f}, {{1, 1, 1}, 0.0f}};
        std::vector<float> black, white;
        for (const auto& [c, a] : cases)
            for (int k = 0; k < 3; ++k) {
                black.push_back(a * c[k]);
                white.push_back(a * c[k] + (1.0f - a));
            }
        const auto rgba = coverageFromBackgrounds(black, white);
        for (size_t i = 0; i < cases.size(); ++i) {
            QVERIFY(std::abs(rgba[i].a - cases[i].second) < 1e-6f);
            if (cases[i].second > 0.0f)
                QVERIFY(glm::all(glm::lessThan(glm::abs(unpremultiply(rgba[i]) - cases[i].first), glm::vec3(1e-5f))));
            else
                QCOMPARE(unpremultiply(rgba[i]), glm::vec3(0.0f));
        }
        // Broken input (NaN) stays opaque rather than poisoning the alpha channel.
        const auto broken = coverageFromBackgrounds({NAN, 0, 0}, {1, 1, 1});
        QCOMPARE(broken[0].a, 1.0f);
    }
};

QTEST_APPLESS_MAIN(TiledRenderTest)
#include "test_tiled_render.moc"
