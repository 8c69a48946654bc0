// Takes the editor screenshots of the README and docs/ (docs/tools/take-screenshots.sh runs it under
// Xvfb at 1920 x 1080): the real main window on settings of its own, a built-in preset on a generated
// torus model, then the overview, the HDRI browser, the A/B comparison and the pixel probe, each
// grabbed from the widgets (the GL viewport included) and written as PNG below 400 KB.
// Usage: editor_screenshots OUT_DIR [PRESET_ID]
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/environment_panel.h"
#include "editor/panels/hdri_browser_panel.h"
#include "editor/panels/preset_library_panel.h"
#include "editor/viewport/ab_snapshot.h"
#include "editor/viewport/environment_loader.h"
#include "editor/viewport/model_loader.h"
#include "editor/viewport/pixel_probe.h"
#include "editor/viewport/viewport_widget.h"
#include "support/editor/editor_fixture.h"

#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>
#include <nlohmann/json.hpp>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QScreen>
#include <QStandardPaths>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace lookbench;
using namespace lookbench::editor;

namespace {

constexpr qint64 kMaxBytes = 400 * 1024;

// A torus (major radius 1, minor 0.38) with normals and UVs as an embedded-buffer glTF.
bool writeTorus(const QString& path)
{
    constexpr int kU = 96, kV = 48;
    constexpr float kMajor = 1.0f, kMinor = 0.38f;
    std::vector<float> positions, normals, uvs;
    std::vector<std::uint32_t> indices;
    for (int i = 0; i <= kU; ++i)
        for (int j = 0; j <= kV; ++j) {
            const float u = 2.0f * float(M_PI) * float(i) / kU, v = 2.0f * float(M_PI) * float(j) / kV;
            const float cx = std::cos(u), cz = std::sin(u);
            const float nx = std::cos(v) * cx, ny = std::sin(v), nz = std::cos(v) * cz;
            positions.insert(positions.end(), {kMajor * cx + kMinor * nx, kMinor * ny + kMinor, kMajor * cz + kMinor * nz});
            normals.insert(normals.end(), {nx, ny, nz});
            uvs.insert(uvs.end(), {3.0f * float(i) / kU, float(j) / kV});
        }
    for (int i = 0; i < kU; ++i)
        for (int j = 0; j < kV; ++j) {
            const std::uint32_t a = std::uint32_t(i * (kV + 1) + j), b = a + kV + 1;
            indices.insert(indices.end(), {a, a + 1, b, b, a + 1, b + 1});
        }
    QByteArray buffer;
    const auto append = [&buffer](const void* data, size_t bytes) { buffer.append(static_cast<const char*>(data), qsizetype(bytes)); };
    append(positions.data(), positions.size() * 4);
    append(normals.data(), normals.size() * 4);
    append(uvs.data(), uvs.size() * 4);
    append(indices.data(), indices.size() * 4);
    const size_t vertices = positions.size() / 3;
    using nlohmann::json;
    const auto view = [](size_t offset, size_t length) { return json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}}; };
    const json doc = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", {0}}}})},
        {"nodes", json::array({{{"mesh", 0}, {"name", "torus"}}})},
        {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
                                                              {"indices", 3}}})}}})},
        {"buffers", json::array({{{"byteLength", buffer.size()},
                                  {"uri", "data:application/octet-stream;base64," + buffer.toBase64().toStdString()}}})},
        {"bufferViews", json::array({view(0, vertices * 12), view(vertices * 12, vertices * 12),
                                     view(vertices * 24, vertices * 8), view(vertices * 32, indices.size() * 4)})},
        {"accessors",
         json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", vertices}, {"type", "VEC3"},
                       {"min", {-kMajor - kMinor, 0.0f, -kMajor - kMinor}}, {"max", {kMajor + kMinor, 2 * kMinor, kMajor + kMinor}}},
                      {{"bufferView", 1}, {"componentType", 5126}, {"count", vertices}, {"type", "VEC3"}},
                      {{"bufferView", 2}, {"componentType", 5126}, {"count", vertices}, {"type", "VEC2"}},
                      {{"bufferView", 3}, {"componentType", 5125}, {"count", indices.size()}, {"type", "SCALAR"}}})},
    };
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(QByteArray::fromStdString(doc.dump())) > 0;
}

// A small lat-long sky: a horizon gradient of `warmth` with a sun at `sunX` (a fraction of the width).
bool writeSky(const QString& path, float warmth, float sunX)
{
    constexpr int kWidth = 256, kHeight = 128;
    std::vector<float> px(size_t(kWidth) * kHeight * 3);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const float up = 1.0f - 2.0f * float(y) / kHeight; // 1 at the zenith, -1 at the nadir
            const float sun = std::exp(-300.0f * (std::pow(float(x) / kWidth - sunX, 2.0f) + std::pow(up - 0.25f, 2.0f)));
            float* p = &px[(size_t(y) * kWidth + size_t(x)) * 3];
            const float sky = up > 0.0f ? 1.0f : 0.15f;
            p[0] = sky * (0.4f + warmth * (1.0f - std::abs(up))) + 40.0f * sun;
            p[1] = sky * (0.5f + 0.3f * warmth * (1.0f - std::abs(up))) + 30.0f * sun;
            p[2] = sky * (0.9f - 0.5f * warmth) * (0.5f + 0.5f * std::max(up, 0.0f)) + 20.0f * sun;
        }
    return test::writeImageFile(path.toStdString(), kWidth, kHeight, 3, OIIO::TypeDesc::FLOAT, px);
}

// Lets queued work (bakes, thumbnails, repaints) run for `ms`.
void settle(int ms)
{
    QTest::qWait(ms);
    QApplication::processEvents();
}

// Writes `image` as PNG, scaled down in steps until it is under kMaxBytes.
bool save(QImage image, const QString& path)
{
    for (int attempt = 0; attempt < 8; ++attempt) {
        const QString temp = path + ".tmp.png";
        if (!image.save(temp, "PNG"))
            return false;
        if (QFileInfo(temp).size() <= kMaxBytes) {
            QFile::remove(path);
            const bool ok = QFile::rename(temp, path);
            std::printf("wrote %s (%dx%d, %lld KB)\n", qPrintable(path), image.width(), image.height(),
                        QFileInfo(path).size() / 1024);
            return ok;
        }
        image = image.scaledToWidth(int(image.width() * 0.85), Qt::SmoothTransformation);
    }
    return false;
}

int fail(const char* what)
{
    std::fprintf(stderr, "editor_screenshots: %s\n", what);
    return 1;
}

} // namespace

int main(int argc, char** argv)
{
    configureSurfaceFormat();
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true); // the user's caches and data are left alone
    if (argc < 2)
        return fail("usage: editor_screenshots OUT_DIR [PRESET_ID]");
    const QString out = QString::fromLocal8Bit(argv[1]);
    const QString presetId = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QStringLiteral("car_paint");
    if (!QDir().mkpath(out))
        return fail("cannot make the output folder");

    test::EditorFixture editor;
    if (!editor.show())
        return fail("the window did not show");
    MainWindow* window = editor.window();
    window->setGeometry(window->screen()->geometry()); // the whole virtual screen
    if (!editor.waitForRenderer() || !editor.waitForEnvironment())
        return fail("no renderer or environment");

    QString presetJson;
    for (const PresetEntry& entry : PresetLibraryPanel::builtIn())
        if (QString::fromStdString(entry.id) == presetId)
            presetJson = QString::fromStdString(entry.jsonPath.string());
    QString error;
    if (presetJson.isEmpty() || !window->openMaterial(presetJson, &error))
        return fail(qPrintable("no preset " + presetId + " " + error));
    const QString torus = editor.filePath("torus.gltf");
    if (!writeTorus(torus))
        return fail("cannot write the torus model");
    window->openModel(torus);
    if (!QTest::qWaitFor([&] { return !window->modelLoader()->isBusy() && window->modelLoader()->current(); }, 60000))
        return fail("the model did not load");
    // The preset on the model too, the preview sphere back beside it, both framed.
    window->document()->edit("screenshot", [](SceneDescription& d) {
        d.objects.applyMaterialToModel = true;
        d.objects.showSphere = true;
    });
    window->viewport()->frameVisible();
    if (!QTest::qWaitFor([&] { return !window->presetLibraryPanel()->thumbnailsPending() &&
                                      !window->hdriBrowser()->thumbnailsPending(); }, 300000))
        return fail("the preset and HDRI thumbnails are not done after 5 minutes");
    settle(1500);

    // 1. The overview, as the editor opens on a preset and a model.
    if (!save(window->grab().toImage(), out + "/editor.png"))
        return fail("cannot write editor.png");

    // 2. The HDRI browser dock beside the viewport, on a folder of generated skies and one broken file.
    const QString folder = editor.filePath("hdris");
    QDir().mkpath(folder);
    for (int i = 0; i < 5; ++i)
        if (!writeSky(folder + QString("/sky_%1.hdr").arg(i + 1), 0.1f + 0.2f * float(i), 0.3f + 0.15f * float(i)))
            return fail("cannot write a sky");
    QFile broken(folder + "/broken.hdr");
    if (!broken.open(QIODevice::WriteOnly) || broken.write("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n") <= 0)
        return fail("cannot write broken.hdr");
    broken.close();
    window->hdriBrowser()->setFolder(folder);
    window->hdriBrowserDock()->show();
    window->hdriBrowserDock()->raise();
    if (!QTest::qWaitFor([&] { return !window->hdriBrowser()->thumbnailsPending(); }, 120000))
        return fail("the HDRI thumbnails are not done after 2 minutes");
    settle(800);
    {
        const QImage whole = window->grab().toImage();
        const QRect dock = window->hdriBrowserDock()->geometry();
        const QRect shot = QRect(dock.left() - dock.width(), 0, 2 * dock.width(), dock.top() + 560).intersected(whole.rect());
        if (!save(whole.copy(shot), out + "/hdri-browser.png"))
            return fail("cannot write hdri-browser.png");
    }

    // 3. A/B: the preset and studio as A, another preset on sunset as B.
    ViewportWidget* view = window->viewport();
    view->abSnapshot()->snapshotAction()->trigger();
    for (const PresetEntry& entry : PresetLibraryPanel::builtIn())
        if (entry.id == "gold")
            window->openMaterial(QString::fromStdString(entry.jsonPath.string()));
    QString sunset;
    for (const QString& path : builtInHdris())
        if (path.endsWith("sunset.exr"))
            sunset = path;
    window->openHdri(sunset);
    if (!editor.waitForEnvironment())
        return fail("the second HDRI did not bake");
    settle(1500);
    if (!save(view->grab().toImage(), out + "/compare-ab.png"))
        return fail("cannot write compare-ab.png");
    view->abSnapshot()->clear();
    window->openMaterial(presetJson); // back to the preset on studio
    window->openHdri(defaultHdriPath());
    if (!editor.waitForEnvironment())
        return fail("the first HDRI did not bake again");

    // 4. The pixel probe: the cursor resting on the model.
    const QPoint over(view->width() / 2, view->height() / 2);
    QTest::mouseMove(view, over);
    if (!QTest::qWaitFor([&] { return view->probeOverlay()->isVisible(); }, 10000))
        return fail("the pixel probe did not show");
    settle(600);
    QImage probe = view->grab().toImage();
    {
        // The grab has no cursor: a ring marks where it rests.
        QPainter painter(&probe);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(QPen(Qt::white, 2));
        const QPointF at = QPointF(over) * probe.devicePixelRatio();
        painter.drawEllipse(at, 7, 7);
        painter.setPen(QPen(Qt::black, 1));
        painter.drawEllipse(at, 9, 9);
    }
    const QRect lowerLeft(0, probe.height() * 2 / 5, probe.width() * 3 / 5, probe.height() - probe.height() * 2 / 5);
    if (!save(probe.copy(lowerLeft), out + "/pixel-probe.png"))
        return fail("cannot write pixel-probe.png");
    return 0;
}
