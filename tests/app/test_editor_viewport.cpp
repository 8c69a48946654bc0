// The editor end to end under Xvfb: the main window is shown, driven through its public API and its
// panels, and the viewport's frames are read back (display pixels through grabFramebuffer, scene-
// linear pixels through the renderer) and checked against what the edit implies.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/panels/environment_panel.h"
#include "editor/panels/ibl_maps_panel.h"
#include "editor/panels/light_panel.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/object_panel.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/viewport/environment_loader.h"
#include "editor/viewport/viewport_widget.h"
#include "editor/widgets/float_control.h"
#include "editor/widgets/vec3_control.h"
#include "image/hdr_image.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QTest>
#include <QTimer>

#include <cmath>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
constexpr int kW = 160, kH = 120;

using test::HdrFrame;
using test::luminance;

// Mean absolute difference over a pixel rectangle, per channel averaged.
float meanDiff(const HdrFrame& a, const HdrFrame& b, int x0, int y0, int x1, int y1)
{
    double sum = 0.0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const glm::vec3 d = glm::abs(a.at(x, y) - b.at(x, y));
            sum += double(d.r + d.g + d.b) / 3.0;
        }
    return float(sum / double((x1 - x0) * (y1 - y0)));
}

// Writes a PNG so the test needs no binary fixtures: stripes (as a height map: 0 and 1) or a checker.
QString writePattern(const QString& path, bool checker)
{
    QImage image(64, 64, QImage::Format_RGB32);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool on = checker ? ((x / 8) + (y / 8)) % 2 : (x / 8) % 2;
            image.setPixel(x, y, on ? qRgb(230, 230, 230) : qRgb(25, 25, 25));
        }
    image.save(path);
    return path;
}
} // namespace

class EditorViewportTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;

    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }
    ViewportWidget* view() { return m_editor.viewport(); }
    HdrFrame render() { return m_editor.renderHdr(kW, kH); }
    void edit(const std::function<void(SceneDescription&)>& change) { doc()->edit("test", change); }
    void undoAll() { m_editor.undoAll(); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_editor.open());
        // The built-in default scene: the shipped default HDRI and the sphere.
        QCOMPARE(QFileInfo(window()->environmentLoader()->bakedPath()).fileName(), QString("studio.exr"));
        QVERIFY(doc()->scene().objects.showSphere);
    }
    void cleanup()
    {
        if (window()) // the last test closes it
            undoAll();
    }

    void sphereIsLitAndFinite()
    {
        const HdrFrame f = render();
        for (float v : f.rgb)
            QVERIFY2(std::isfinite(v) && v >= 0.0f, "every scene-linear pixel is finite and non-negative");
        // The sphere (radius 1 at 3.2 m, fov 40) covers the centre; lit by the studio HDRI and the light.
        QVERIFY2(luminance(f.at(kW / 2, kH / 2)) > 0.02f, qPrintable(QString::number(luminance(f.at(kW / 2, kH / 2)))));
        // The displayed frame, too: grabbed from the widget's framebuffer, not black at the centre.
        const QImage shown = view()->grabFramebuffer();
        const qreal dpr = view()->devicePixelRatioF();
        QCOMPARE(shown.width(), int(std::lround(view()->width() * dpr)));
        const QColor centre = shown.pixelColor(shown.width() / 2, shown.height() / 2);
        QVERIFY2(centre.red() + centre.green() + centre.blue() > 30, qPrintable(centre.name()));
    }

    void lowerRoughnessGivesSharperHighlight()
    {
        // Driven through the Material panel's controls as a user would.
        auto highlight = [this](double roughness) {
            window()->materialPanel()->roughness()->spinBox()->setValue(roughness);
            const HdrFrame f = render();
            float peak = 0.0f;
            for (int y = 0; y < kH; ++y)
                for (int x = kW / 4; x < 3 * kW / 4; ++x)
                    peak = std::max(peak, luminance(f.at(x, y)));
            int bright = 0; // pixels within half of the peak: the highlight's area
            for (int y = 0; y < kH; ++y)
                for (int x = kW / 4; x < 3 * kW / 4; ++x)
                    bright += luminance(f.at(x, y)) > 0.5f * peak;
            return std::pair{peak, bright};
        };
        const auto [roughPeak, roughArea] = highlight(0.7);
        const auto [sharpPeak, sharpArea] = highlight(0.08);
        QCOMPARE(doc()->scene().material.roughness, 0.08f);
        qInfo("highlight peak luminance %.3f (r 0.08) vs %.3f (r 0.7); area %d vs %d px", sharpPeak, roughPeak,
              sharpArea, roughArea);
        QVERIFY2(sharpPeak > 1.5f * roughPeak, qPrintable(QString("%1 vs %2").arg(sharpPeak).arg(roughPeak)));
        QVERIFY2(sharpArea < roughArea, qPrintable(QString("%1 vs %2").arg(sharpArea).arg(roughArea)));
    }

    void heightMapChangesThePlane()
    {
        window()->objectPanel()->setShown(SceneObject::Sphere, false);
        window()->objectPanel()->setShown(SceneObject::Plane, true);
        Camera top = doc()->scene().camera;
        top.pitchDegrees = 50.0f;
        top.target = glm::vec3(0.0f, -1.0f, 0.0f);
        doc()->setCamera(top);
        edit([](SceneDescription& s) { s.material.parallaxScale = 0.1f; });
        // Parallax moves UVs: only a textured surface shows it, so the plane gets a checker first.
        QVERIFY(window()->materialPanel()->slotWidget(TextureSlot::BaseColor)->tryLoad(
            writePattern(m_editor.filePath("checker.png"), true)));
        const HdrFrame flat = render();
        const QString height = writePattern(m_editor.filePath("stripes.png"), false);
        QVERIFY(window()->materialPanel()->slotWidget(TextureSlot::Height)->tryLoad(height));
        QCOMPARE(QString::fromStdString(doc()->scene().material.texture(TextureSlot::Height).path), height);
        QVERIFY(window()->materialPanel()->slotWidget(TextureSlot::Height)->hasThumbnail());
        const HdrFrame bumped = render();
        const float d = meanDiff(flat, bumped, 0, kH / 3, kW, kH);
        QVERIFY2(d > 0.002f, qPrintable(QString::number(d)));
        // Undo of the texture load brings the flat plane back exactly.
        doc()->undoStack()->undo();
        QVERIFY(doc()->scene().material.texture(TextureSlot::Height).empty());
        QVERIFY(!window()->materialPanel()->slotWidget(TextureSlot::Height)->hasThumbnail());
        QVERIFY(meanDiff(flat, render(), 0, 0, kW, kH) < 1e-6f);
        doc()->setCamera(Camera{});
    }

    void invalidTextureIsRefusedAndSlotKeepsItsMap()
    {
        const QString good = writePattern(m_editor.filePath("good.png"), true);
        TextureSlotWidget* slot = window()->materialPanel()->slotWidget(TextureSlot::BaseColor);
        QVERIFY(slot->tryLoad(good));
        const QString bad = m_editor.filePath("broken.png");
        QVERIFY(test::writeTextFile(bad.toStdString(), "this is not a PNG"));
        const int steps = doc()->undoStack()->count();
        QVERIFY(!slot->tryLoad(bad));
        QVERIFY2(slot->errorText().contains("broken.png"), qPrintable(slot->errorText()));
        QCOMPARE(QString::fromStdString(doc()->scene().material.texture(TextureSlot::BaseColor).path), good);
        QCOMPARE(doc()->undoStack()->count(), steps);
        QVERIFY(!slot->tryLoad(m_editor.filePath("does-not-exist.png")));
        QVERIFY(slot->errorText().contains("does-not-exist.png"));
    }

    void rotatingTheEnvironmentMovesTheReflection()
    {
        edit([](SceneDescription& s) {
            s.material.metallic = 1.0f;
            s.material.roughness = 0.05f;
            s.light.enabled = false;
        });
        const HdrFrame before = render();
        window()->environmentPanel()->rotation()->spinBox()->setValue(90.0);
        QCOMPARE(doc()->scene().environment.rotationDegrees, 90.0f);
        const HdrFrame after = render();
        // The sphere's centre region: a mirror shows a different part of the studio.
        const float d = meanDiff(before, after, kW / 2 - 20, kH / 2 - 20, kW / 2 + 20, kH / 2 + 20);
        qInfo("mean |difference| on the mirror sphere after a 90 degree turn: %.4f", d);
        QVERIFY2(d > 0.01f, qPrintable(QString::number(d)));
        // A full turn is where it started (the same texels, so within RGBA16F rounding).
        window()->environmentPanel()->rotation()->spinBox()->setValue(0.0);
        QVERIFY(meanDiff(before, render(), 0, 0, kW, kH) < 1e-4f);
    }

    void backgroundModesDiffer()
    {
        edit([](SceneDescription& s) { s.objects.showSphere = false; });
        auto withMode = [this](int index) {
            QComboBox* box = window()->environmentPanel()->backgroundBox();
            box->setCurrentIndex(index);
            emit box->activated(index);
            return render();
        };
        const HdrFrame sharp = withMode(0);
        const HdrFrame blurred = withMode(1);
        const HdrFrame solid = withMode(2);
        QCOMPARE(doc()->scene().environment.background, BackgroundMode::SolidColor);
        QVERIFY2(meanDiff(sharp, blurred, 0, 0, kW, kH) > 0.005f, qPrintable(QString::number(meanDiff(sharp, blurred, 0, 0, kW, kH))));
        // Solid colour is the linear background colour itself (not scaled by the environment's EV).
        const glm::vec3 c = doc()->scene().environment.backgroundColor;
        QVERIFY(glm::length(solid.at(5, 5) - c) < 2e-3f);
        QVERIFY(glm::length(solid.at(kW - 5, kH / 2) - c) < 2e-3f);
        QVERIFY(meanDiff(sharp, solid, 0, 0, kW, kH) > 0.01f);
    }

    void resizingAndHidingDocksKeepRenderingCorrect()
    {
        for (QDockWidget* dock : window()->docks())
            dock->hide();
        window()->resize(900, 640);
        QTRY_COMPARE_WITH_TIMEOUT(view()->width(), window()->centralWidget()->width(), 5000);
        const int frames = view()->framesRendered();
        const QImage shown = view()->grabFramebuffer();
        QVERIFY(view()->framesRendered() > frames);
        const qreal dpr = view()->devicePixelRatioF();
        QCOMPARE(shown.width(), int(std::lround(view()->width() * dpr)));
        QCOMPARE(shown.height(), int(std::lround(view()->height() * dpr)));
        const HdrFrame hdr = m_editor.lastHdrFrame();
        QCOMPARE(hdr.width, shown.width());
        QCOMPARE(hdr.height, shown.height());
        QVERIFY(std::isfinite(hdr.centre().r) && hdr.centre().r > 0.02f);
        for (QDockWidget* dock : window()->docks())
            dock->show();
    }

    void idleEditorRendersNothing()
    {
        view()->update();
        // Let the pending frame (and any queued resize) be drawn: on a loaded machine one frame can
        // take longer than a fixed wait, so wait until the count holds still for 400 ms.
        int frames = view()->framesRendered();
        for (int tries = 0; tries < 20; ++tries) {
            QTest::qWait(400);
            if (view()->framesRendered() == frames)
                break;
            frames = view()->framesRendered();
        }
        QTest::qWait(1000);
        QCOMPARE(view()->framesRendered(), frames);
        // An edit asks for exactly the frames it needs, and then it is quiet again.
        edit([](SceneDescription& s) { s.material.roughness = 0.3f; });
        QTRY_VERIFY_WITH_TIMEOUT(view()->framesRendered() > frames, 5000);
        const int after = view()->framesRendered();
        QTest::qWait(1000);
        QCOMPARE(view()->framesRendered(), after);
    }

    void undoRedoOfEachPanelEdit()
    {
        const SceneDescription start = doc()->scene();
        const HdrFrame startFrame = render();
        window()->materialPanel()->metallic()->spinBox()->setValue(1.0);
        window()->environmentPanel()->exposure()->spinBox()->setValue(1.0);
        window()->lightPanel()->intensity()->spinBox()->setValue(80.0);
        window()->objectPanel()->position()->component(1)->setValue(0.5);
        window()->objectPanel()->setShown(SceneObject::Plane, false); // the editor starts with it shown
        QCOMPARE(doc()->undoStack()->count(), 5);
        QVERIFY(window()->isWindowModified());
        QVERIFY(meanDiff(startFrame, render(), 0, 0, kW, kH) > 0.01f);
        undoAll();
        QVERIFY(doc()->scene() == start);
        // The panels show the document again.
        QCOMPARE(window()->materialPanel()->metallic()->value(), double(start.material.metallic));
        QCOMPARE(window()->lightPanel()->intensity()->value(), double(start.light.intensity));
        QVERIFY(!window()->isWindowModified());
        QVERIFY(meanDiff(startFrame, render(), 0, 0, kW, kH) < 1e-6f);
        while (doc()->undoStack()->canRedo())
            doc()->undoStack()->redo();
        QCOMPARE(doc()->scene().light.intensity, 80.0f);
        QCOMPARE(doc()->scene().objects.sphereTransform.position.y, 0.5f);
        QVERIFY(!doc()->scene().objects.showPlane);
    }

    void iblMapsPanelShowsLabelledMips()
    {
        IblMapsPanel* panel = window()->iblMapsPanel();
        const int levels = view()->prefilterLevels();
        QVERIFY(levels >= 2);
        const int last = panel->mapBox()->findData(levels - 1);
        QVERIFY(last >= 0);
        QVERIFY(panel->mapBox()->itemText(last).contains("roughness 1.000"));
        const int irradiance = panel->mapBox()->findData(-2);
        panel->mapBox()->setCurrentIndex(irradiance);
        emit panel->mapBox()->activated(irradiance);
        const HdrImage& image = panel->shownImage();
        QCOMPARE(image.width, 256);
        // E/pi of a real HDRI is positive and smooth; its value readout names the texel.
        QVERIFY(image.at(128, 10).g > 0.0f);
        QVERIFY(panel->valueText(128, 10).startsWith("(128, 10): "));
        const int lut = panel->mapBox()->findData(-3);
        panel->mapBox()->setCurrentIndex(lut);
        emit panel->mapBox()->activated(lut);
        // CONVENTIONS: the bottom-right texel (NdotV = 1, roughness 0) holds (1, 0).
        const HdrImage& table = panel->shownImage();
        const glm::vec3 corner = table.at(table.width - 1, table.height - 1);
        QVERIFY2(std::abs(corner.r - 1.0f) < 0.02f && corner.g < 0.02f, qPrintable(QString::number(corner.r)));
    }

    void switchingHdriKeepsOldUntilReadyAndReportsErrors()
    {
        const QString sunset = QFileInfo(defaultHdriPath()).dir().filePath("sunset.exr");
        const HdrFrame studio = render();
        // The bake runs in a shared context on its own thread: the UI's event loop keeps turning
        // (a 1 ms timer fires) while the new HDRI loads and bakes.
        QVERIFY(view()->bakesOffUiThread());
        int ticks = 0;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, [&] { ++ticks; });
        ticker.start(1);
        window()->openHdri(sunset);
        QVERIFY(window()->environmentLoader()->isBusy() || window()->environmentLoader()->bakedPath() == sunset);
        QVERIFY(m_editor.waitForEnvironment());
        ticker.stop();
        qInfo("UI timer ticks while sunset.exr loaded and baked: %d", ticks);
        QVERIFY(ticks > 5);
        QCOMPARE(window()->environmentLoader()->bakedPath(), sunset);
        QVERIFY(meanDiff(studio, render(), 0, 0, kW, kH) > 0.01f);

        const QString bad = m_editor.filePath("corrupt.exr");
        QVERIFY(test::writeTextFile(bad.toStdString(), "not an exr"));
        const HdrFrame beforeBad = render();
        window()->openHdri(bad);
        QTRY_VERIFY_WITH_TIMEOUT(!window()->environmentLoader()->isBusy(), 30000);
        QVERIFY2(window()->environmentPanel()->statusText().contains("corrupt.exr"),
                 qPrintable(window()->environmentPanel()->statusText()));
        QCOMPARE(window()->environmentLoader()->bakedPath(), sunset);
        QVERIFY(meanDiff(beforeBad, render(), 0, 0, kW, kH) < 1e-6f);
        undoAll();
        QVERIFY(m_editor.waitForEnvironment());
        QCOMPARE(QFileInfo(window()->environmentLoader()->bakedPath()).fileName(), QString("studio.exr"));
    }

    // A wide HDRI shows a coarse preview bake (64 cube) before its full one (256); a 1024-wide one
    // goes straight to the full bake, which is over before a preview would be on screen.
    void wideHdriShowsACoarsePreviewFirst()
    {
        const int w = 4096, h = 2048;
        std::vector<float> rgb(size_t(w) * h * 3);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                float* p = &rgb[(size_t(y) * w + x) * 3];
                p[0] = 0.2f + 0.8f * float(y < h / 2); // bright sky, dark ground
                p[1] = 0.3f;
                p[2] = 0.2f + float(x) / float(w);
            }
        const QString wide = m_editor.filePath("wide4096.exr");
        QCOMPARE(QString::fromStdString(writeExr(wide.toStdString(), w, h, rgb.data(), true)), QString());

        std::vector<int> sizes;
        QStringList progress;
        const auto c1 = connect(view(), &ViewportWidget::environmentChanged, [&] { sizes.push_back(view()->environmentSize()); });
        const auto c2 = connect(window()->environmentLoader(), &EnvironmentLoader::progress,
                                [&](const QString& t) { progress << t; });
        window()->openHdri(wide);
        QVERIFY(m_editor.waitForEnvironment());
        QCOMPARE(window()->environmentLoader()->bakedPath(), wide);
        QCOMPARE(sizes, (std::vector<int>{64, 256}));
        QVERIFY2(progress.filter("Preview of wide4096.exr").size() == 1, qPrintable(progress.join(" | ")));

        sizes.clear();
        undoAll(); // back to the 1024-wide studio.exr
        QVERIFY(m_editor.waitForEnvironment());
        disconnect(c1);
        disconnect(c2);
        QCOMPARE(QFileInfo(window()->environmentLoader()->bakedPath()).fileName(), QString("studio.exr"));
        QCOMPARE(sizes, (std::vector<int>{256}));
    }

    void replacedEnvironmentsAreReusedAndFullyRewritten()
    {
        // studio -> sunset -> studio -> sunset: from the second switch on, the bake writes into the
        // textures of the environment it replaced two switches before (IblBaker::recycle, after a
        // fence on the UI context's last frames). Each frame must be the fresh bake's, not a mix.
        const QString sunset = QFileInfo(defaultHdriPath()).dir().filePath("sunset.exr");
        const QString studio = QFileInfo(defaultHdriPath()).dir().filePath("studio.exr");
        window()->openHdri(studio);
        QVERIFY(m_editor.waitForEnvironment());
        const HdrFrame studioFirst = render();
        const int before = view()->recycledEnvironments();
        window()->openHdri(sunset);
        QVERIFY(m_editor.waitForEnvironment());
        const HdrFrame sunsetFirst = render();
        window()->openHdri(studio);
        QVERIFY(m_editor.waitForEnvironment());
        const HdrFrame studioAgain = render();
        window()->openHdri(sunset);
        QVERIFY(m_editor.waitForEnvironment());
        const HdrFrame sunsetAgain = render();
        QCOMPARE(window()->environmentLoader()->bakedPath(), sunset);
        QVERIFY2(view()->recycledEnvironments() >= before + 3, qPrintable(QString::number(view()->recycledEnvironments())));
        // The bakes are deterministic: a reused texture holds exactly what a fresh one would.
        QCOMPARE(meanDiff(studioFirst, studioAgain, 0, 0, kW, kH), 0.0f);
        QCOMPARE(meanDiff(sunsetFirst, sunsetAgain, 0, 0, kW, kH), 0.0f);
        QVERIFY(meanDiff(studioFirst, sunsetFirst, 0, 0, kW, kH) > 0.01f);
        undoAll();
        QVERIFY(m_editor.waitForEnvironment());
    }

    void exportPngAndExr()
    {
        const QString png = m_editor.filePath("shot.png");
        QString error;
        QVERIFY2(window()->exportImage(png, 200, 150, &error), qPrintable(error));
        const QImage image(png);
        QCOMPARE(image.size(), QSize(200, 150));
        const QColor centre = image.pixelColor(100, 75);
        QVERIFY2(centre.red() + centre.green() + centre.blue() > 30, qPrintable(centre.name()));
        const QString exr = m_editor.filePath("shot.exr");
        QVERIFY2(window()->exportImage(exr, 200, 150, &error), qPrintable(error));
        HdrLoadReport report;
        std::string loadError;
        const auto hdr = loadHdri(exr.toStdString(), &report, &loadError);
        QVERIFY2(hdr, loadError.c_str());
        QCOMPARE(hdr->width, 200);
        QCOMPARE(report.nanCount + report.infCount + report.negativeCount, 0LL);
        QVERIFY(hdr->at(100, 75).g > 0.02f);
        // Scene-linear: the same pixels the renderer holds, before exposure and tonemapping.
        const std::vector<float> direct = view()->renderHdrImage(200, 150);
        const size_t i = (75 * 200 + 100) * 3;
        QVERIFY(std::abs(hdr->at(100, 75).g - direct[i + 1]) < 1e-3f * std::max(1.0f, direct[i + 1]));
        // At the viewport's own size the export is the frame on screen, the right way up.
        const QImage shown = view()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
        const QString same = m_editor.filePath("same.png");
        QVERIFY(window()->exportImage(same, shown.width(), shown.height(), &error));
        const QImage exported = QImage(same).convertToFormat(QImage::Format_RGB888);
        QCOMPARE(exported.size(), shown.size());
        double diff = 0.0;
        for (int y = 0; y < shown.height(); y += 4)
            for (int x = 0; x < shown.width(); x += 4) {
                const QRgb a = shown.pixel(x, y), b = exported.pixel(x, y);
                diff += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
            }
        diff /= 3.0 * (shown.height() / 4) * (shown.width() / 4);
        qInfo("export vs screen: mean |difference| %.3f of 255", diff);
        QVERIFY2(diff < 1.0, qPrintable(QString::number(diff))); // identical renders; MSAA resolve may differ by a level
        QVERIFY(!window()->exportImage(m_editor.filePath("shot.bmp"), 10, 10, &error));
        QVERIFY(error.contains("shot.bmp"));
    }

    void saveOpenAndTheModifiedFlag()
    {
        edit([](SceneDescription& s) {
            s.material.name = "Brushed";
            s.material.roughness = 0.2f;
        });
        QVERIFY(window()->isWindowModified());
        QVERIFY(window()->windowTitle().contains("[*]"));
        const QString path = m_editor.filePath("brushed.json");
        QString error;
        QVERIFY2(window()->saveMaterialAs(path, &error), qPrintable(error));
        QVERIFY(!window()->isWindowModified());
        QVERIFY(window()->windowTitle().startsWith("brushed.json"));
        QCOMPARE(window()->recentMaterials().first(), QFileInfo(path).absoluteFilePath());
        edit([](SceneDescription& s) { s.material.roughness = 0.9f; });
        QVERIFY(window()->isWindowModified());
        QVERIFY(window()->openMaterial(path, &error));
        QCOMPARE(doc()->scene().material.roughness, 0.2f);
        QCOMPARE(window()->materialPanel()->roughness()->value(), 0.2);
        QVERIFY(!window()->isWindowModified());
        QVERIFY(!window()->openMaterial(m_editor.filePath("missing.json"), &error));
        QVERIFY(error.contains("missing.json"));
        QCOMPARE(doc()->materialPath(), QFileInfo(path).absoluteFilePath());
    }

    void closeAsksAboutUnsavedChangesAndLayoutPersists()
    {
        edit([](SceneDescription& s) { s.material.metallic = 0.5f; });
        int asked = 0;
        window()->setSavePrompt([&](const QString&) { ++asked; return QMessageBox::Cancel; });
        QVERIFY(!window()->close());
        QCOMPARE(asked, 1);
        QVERIFY(window()->isVisible());
        window()->docks().at(0)->hide(); // the material dock
        window()->environmentPanel()->rotation()->spinBox()->setValue(33.0);
        window()->setSavePrompt([&](const QString&) { ++asked; return QMessageBox::Discard; });
        QVERIFY(window()->close());
        QCOMPARE(asked, 2);
        m_editor.closeWindow();

        // A new window on the same settings file.
        QVERIFY(m_editor.show());
        const MainWindow& again = *window();
        QVERIFY(!again.docks().at(0)->isVisible());
        QVERIFY(again.docks().at(1)->isVisible());
        QCOMPARE(again.document()->scene().environment.rotationDegrees, 33.0f);
        QVERIFY(!again.isWindowModified());
        QVERIFY(m_editor.waitForEnvironment());
        m_editor.closeWindow();
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorViewportTest)
#include "test_editor_viewport.moc"
