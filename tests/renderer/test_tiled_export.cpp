// Image export in tiles (render/tiled_export.h) on the real renderer: a tiled export is the untiled
// one (seamless), a transparent one's alpha is the sphere's coverage (the analytic disc), a 4096 x
// 4096 export has that size, and supersampling smooths the silhouette.
#include "render/tiled_export.h"

#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;
using render::ExportSettings;
using render::TiledExport;

namespace {

std::vector<std::uint8_t> exportPixels(SceneRenderer& renderer, const SceneDescription& scene,
                                       const ExportSettings& settings, int* tiles = nullptr)
{
    TiledExport image(renderer, scene, settings);
    while (image.renderNextTile()) {
    }
    if (!image.error().empty())
        qFatal("export failed: %s", image.error().c_str());
    if (tiles)
        *tiles = image.tileCount();
    return image.pixels();
}

struct Difference {
    int largest = 0;
    double meanAbs = 0.0;
    size_t differing = 0;
};
Difference compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b)
{
    Difference d;
    for (size_t i = 0; i < a.size(); ++i) {
        const int e = std::abs(int(a[i]) - int(b[i]));
        d.largest = std::max(d.largest, e);
        d.meanAbs += e;
        d.differing += e != 0;
    }
    d.meanAbs /= double(a.size());
    return d;
}

// The sphere of bareScene() (radius 1, centred, seen head on): its silhouette is a circle of NDC
// radius tan(asin(1 / distance)) / tan(fovY / 2) in y (times the aspect in pixels of x).
double discRadiusPixels(const Camera& c, int height)
{
    return std::tan(std::asin(1.0 / c.distance)) / std::tan(glm::radians(double(c.fovYDegrees)) * 0.5) * 0.5 * height;
}

} // namespace

class TiledExportTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    void tiledEqualsUntiled()
    {
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription scene = bareScene();
        scene.light.enabled = true; // a highlight and the light's marker cross tile edges too
        scene.material.roughness = 0.3f;
        scene.material.metallic = 0.5f;
        for (const auto& [supersample, transparent] : {std::pair{1, false}, std::pair{2, false}, std::pair{1, true}}) {
            ExportSettings whole{250, 160, supersample, transparent, 1024};
            ExportSettings tiled = whole;
            tiled.tileSide = 64 * supersample; // 4 x 3 tiles of 64 output pixels, the last ones partial
            int wholeTiles = 0, tiledTiles = 0;
            const auto a = exportPixels(gpu.renderer, scene, whole, &wholeTiles);
            const auto b = exportPixels(gpu.renderer, scene, tiled, &tiledTiles);
            QCOMPARE(wholeTiles, 1);
            QCOMPARE(tiledTiles, 12);
            const Difference d = compare(a, b);
            qInfo("supersample %d transparent %d: largest difference %d code values, %zu of %zu channel values "
                  "differ, mean %.5f",
                  supersample, int(transparent), d.largest, d.differing, a.size(), d.meanAbs);
            // The tiles' matrices differ from the whole view's by float rounding (below 0.005 px, see
            // tests/math/test_tiled_render.cpp): an edge sample may flip, which is one MSAA sample of
            // 4 at the silhouette (up to 1/4 of the contrast there) in a handful of pixels.
            QVERIFY(d.differing <= a.size() / 1000);
            QVERIFY(d.meanAbs < 0.05);
        }
    }

    // The point light's shadow falls on tiles that do not show the sphere: those tiles still draw it,
    // with the same shadow map as the whole frame (the casters are not culled by the tile's view).
    void tiledShadowsEqualUntiled()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(0.2f)));
        SceneDescription scene = bareScene();
        scene.objects.sphereTransform.position = glm::vec3(-1.2f, 0.0f, 0.0f);
        scene.objects.sphereTransform.scale = glm::vec3(0.6f);
        scene.objects.showPlane = true;
        scene.objects.planeTransform.position = glm::vec3(0.0f, -0.6f, 0.0f);
        scene.objects.planeTransform.scale = glm::vec3(8.0f, 1.0f, 8.0f);
        scene.camera.pitchDegrees = 35.0f;
        scene.light.enabled = true;
        scene.light.castsShadows = true;
        scene.light.position = glm::vec3(-3.0f, 1.6f, 0.0f); // low on the left: the shadow falls right
        scene.light.intensity = 20.0f;
        ExportSettings whole{256, 128, 1, false, 1024};
        ExportSettings tiled = whole;
        tiled.tileSide = 64;
        const auto a = exportPixels(gpu.renderer, scene, whole);
        const auto b = exportPixels(gpu.renderer, scene, tiled);
        SceneDescription unshadowed = scene;
        unshadowed.light.castsShadows = false;
        const auto c = exportPixels(gpu.renderer, unshadowed, whole);
        const Difference d = compare(a, b), shadow = compare(a, c);
        qInfo("shadows: tiled vs whole %zu of %zu values differ (largest %d); the shadow itself changes %zu",
              d.differing, a.size(), d.largest, shadow.differing);
        QVERIFY(shadow.differing > a.size() / 50); // the shadow is there to be cut
        QVERIFY(d.differing <= a.size() / 1000);
        QVERIFY(d.meanAbs < 0.05);
    }

    void transparentAlphaIsTheCoverage()
    {
        HeadlessRenderer gpu(makeFaceEnvironment(sixColours()));
        SceneDescription scene = bareScene();
        scene.options.msaaSamples = 1;
        const int w = 160, h = 120;
        const auto rgba = exportPixels(gpu.renderer, scene, {w, h, 1, true, 64});
        const auto opaque = exportPixels(gpu.renderer, scene, {w, h, 1, false, 64});
        const double radius = discRadiusPixels(scene.camera, h);
        int checked = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double r = std::hypot(x + 0.5 - w * 0.5, y + 0.5 - h * 0.5);
                if (std::abs(r - radius) < 1.0)
                    continue; // the tessellated silhouette
                const size_t i = (size_t(y) * size_t(w) + size_t(x));
                const std::uint8_t alpha = rgba[i * 4 + 3];
                QCOMPARE(int(alpha), r < radius ? 255 : 0);
                if (r < radius) // the surface's colour is the opaque export's (to the display path's one step)
                    for (int k = 0; k < 3; ++k)
                        QVERIFY(std::abs(int(rgba[i * 4 + size_t(k)]) - int(opaque[i * 3 + size_t(k)])) <= 1);
                else
                    QCOMPARE(int(rgba[i * 4]) + rgba[i * 4 + 1] + rgba[i * 4 + 2], 0);
                ++checked;
            }
        QVERIFY(checked > w * h * 9 / 10);

        // Supersampled, the edge gets partial alpha, and the mean alpha is the disc's area.
        const auto smooth = exportPixels(gpu.renderer, scene, {w, h, 4, true, 1024});
        double sum = 0.0;
        int partial = 0;
        for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
            sum += smooth[i * 4 + 3] / 255.0;
            partial += smooth[i * 4 + 3] > 0 && smooth[i * 4 + 3] < 255;
        }
        const double disc = 3.14159265358979 * radius * radius;
        qInfo("coverage %.1f px, analytic disc %.1f px (%d partially covered pixels)", sum, disc, partial);
        // The 64-segment sphere's polygon is slightly inside its circle (cos(pi / 64) in radius).
        QVERIFY(std::abs(sum - disc) < 0.01 * disc);
        QVERIFY(partial > int(2.0 * 3.14159 * radius * 0.5));
    }

    void exports4096SquareInTiles()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(0.5f)));
        SceneDescription scene = bareScene();
        scene.options.msaaSamples = 1;
        TiledExport image(gpu.renderer, scene, {4096, 4096});
        QCOMPARE(image.tileCount(), 16);
        while (image.renderNextTile()) {
        }
        QVERIFY2(image.error().empty(), image.error().c_str());
        TempDir dir;
        QCOMPARE(image.writePng(dir.file("big.png")), std::string());
        const auto file = readImageBytes(dir.file("big.png"));
        QCOMPARE(file.width, 4096);
        QCOMPARE(file.height, 4096);
        QCOMPARE(file.channels, 3);
        // The sphere is in the middle, the sky at the corners.
        QVERIFY(file.at(2048, 2048, 0) != file.at(5, 5, 0) || file.at(2048, 2048, 1) != file.at(5, 5, 1));
    }

    void badSettingsAreRefused()
    {
        HeadlessRenderer gpu;
        const SceneDescription scene = bareScene();
        TiledExport tooBig(gpu.renderer, scene, {8193, 10});
        QVERIFY(!tooBig.renderNextTile());
        QCOMPARE(tooBig.error(), std::string("the size 8193 x 10 is outside 1..8192"));
        TiledExport badFactor(gpu.renderer, scene, {10, 10, 5});
        QVERIFY(!badFactor.renderNextTile());
        QCOMPARE(badFactor.error(), std::string("supersampling 5 is outside 1..4"));
        QVERIFY(tooBig.writePng("/nonexistent/x.png").find("outside") != std::string::npos);
    }
};

QTEST_MAIN(TiledExportTest)
#include "test_tiled_export.moc"
