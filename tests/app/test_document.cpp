// The editor document without any window: undo / redo of each edit kind, slider-drag merging,
// the modified flag, camera moves staying out of the history, and settings round trips.
#include "editor/camera/camera_input.h"
#include "editor/document/scene_document.h"
#include "editor/settings/recent_files.h"
#include "editor/settings/scene_settings.h"
#include "scene/camera.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace lookbench;
using namespace lookbench::editor;

class DocumentTest : public QObject {
    Q_OBJECT
private slots:
    void undoRedoEachEditKind_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("material factor") << 0;
        QTest::newRow("texture") << 1;
        QTest::newRow("environment") << 2;
        QTest::newRow("light") << 3;
        QTest::newRow("objects") << 4;
        QTest::newRow("display") << 5;
    }
    void undoRedoEachEditKind()
    {
        QFETCH(int, kind);
        SceneDocument doc;
        const SceneDescription before = doc.scene();
        QSignalSpy changed(&doc, &SceneDocument::changed);
        ScenePart expected{};
        switch (kind) {
        case 0:
            doc.edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.1f; });
            expected = ScenePart::Material;
            break;
        case 1:
            doc.edit("Load height map", [](SceneDescription& s) {
                s.material.texture(TextureSlot::Height).path = "/tmp/height.png";
            });
            expected = ScenePart::Material;
            break;
        case 2:
            doc.edit("Rotate environment", [](SceneDescription& s) { s.environment.rotationDegrees = 90.0f; });
            expected = ScenePart::Environment;
            break;
        case 3:
            doc.edit("Light colour", [](SceneDescription& s) { s.light.color = {1.0f, 0.5f, 0.25f}; });
            expected = ScenePart::Light;
            break;
        case 4:
            doc.edit("Show plane", [](SceneDescription& s) { s.objects.showPlane = true; });
            expected = ScenePart::Objects;
            break;
        case 5:
            doc.edit("Tonemapper", [](SceneDescription& s) { s.display.tonemapper = Tonemapper::AgX; });
            expected = ScenePart::Display;
            break;
        }
        const SceneDescription after = doc.scene();
        QVERIFY(!(after == before));
        QCOMPARE(changed.count(), 1);
        QCOMPARE(changed.last().at(0).value<SceneParts>(), SceneParts(expected));
        QVERIFY(doc.isModified());

        doc.undoStack()->undo();
        QVERIFY(doc.scene() == before);
        QVERIFY(!doc.isModified());
        QCOMPARE(changed.last().at(0).value<SceneParts>(), SceneParts(expected));

        doc.undoStack()->redo();
        QVERIFY(doc.scene() == after);
        QVERIFY(doc.isModified());
    }

    void noOpEditRecordsNothing()
    {
        SceneDocument doc;
        doc.edit("Nothing", [](SceneDescription& s) { s.material.roughness = s.material.roughness; });
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(!doc.isModified());
    }

    void sliderDragMergesUntilReleased()
    {
        SceneDocument doc;
        const int key = SceneDocument::mergeKeyFor("roughness");
        for (float r : {0.4f, 0.3f, 0.2f})
            doc.edit("Roughness", [r](SceneDescription& s) { s.material.roughness = r; }, key);
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.endMerge();
        doc.edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.9f; }, key);
        QCOMPARE(doc.undoStack()->count(), 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.roughness, 0.2f);
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.roughness, 0.5f); // Material's default
    }

    void cameraIsNavigationNotAnEdit()
    {
        SceneDocument doc;
        doc.edit("Metallic", [](SceneDescription& s) { s.material.metallic = 1.0f; });
        Camera moved = doc.scene().camera;
        moved.yawDegrees = 45.0f;
        doc.setCamera(moved);
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.undoStack()->undo();
        // Undoing the material edit keeps the view where the user left it.
        QCOMPARE(doc.scene().camera.yawDegrees, 45.0f);
        QCOMPARE(doc.scene().material.metallic, 0.0f);
        QVERIFY(!doc.isModified());
    }

    void loadAndSaveDriveTheModifiedFlag()
    {
        SceneDocument doc;
        QSignalSpy modified(&doc, &SceneDocument::modifiedChanged);
        doc.edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.25f; });
        QCOMPARE(modified.count(), 1);
        QCOMPARE(modified.last().at(0).toBool(), true);
        doc.markSaved("/tmp/a.json");
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.materialPath(), QString("/tmp/a.json"));
        // Undo past the save point is a modification again.
        doc.undoStack()->undo();
        QVERIFY(doc.isModified());

        Material m;
        m.name = "Loaded";
        m.metallic = 1.0f;
        doc.loadMaterial(m, "/tmp/b.json");
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.undoStack()->count(), 0);
        QCOMPARE(doc.scene().material.name, std::string("Loaded"));
    }

    void mouseInputMapsToOrbitPanZoom()
    {
        Camera level;
        level.pitchDegrees = 0.0f;
        // yaw 0, pitch 0 looks from +Z (CONVENTIONS: right-handed, +Y up).
        QVERIFY(glm::length(cameraPosition(level) - glm::vec3(0, 0, level.distance)) < 1e-5f);
        Camera turned = level;
        orbitByPixels(turned, 100.0f, 50.0f);
        QCOMPARE(turned.yawDegrees, -30.0f);  // 0.3 degrees per pixel
        QCOMPARE(turned.pitchDegrees, 15.0f);
        QVERIFY(std::abs(glm::length(cameraPosition(turned) - turned.target) - turned.distance) < 1e-5f);
        Camera pole = level;
        orbitByPixels(pole, 0.0f, 1e6f);
        QVERIFY(pole.pitchDegrees < 89.01f); // clamped short of the pole, where yaw is undefined
        // Dragging down by the full viewport height moves the target up by the visible height.
        Camera panned = level;
        panByPixels(panned, 0.0f, 600.0f, 800.0f, 600.0f);
        const float visible = 2.0f * level.distance * std::tan(glm::radians(level.fovYDegrees) * 0.5f);
        QVERIFY2(std::abs(panned.target.y - visible) < 1e-4f, qPrintable(QString::number(panned.target.y)));
        Camera zoomed = level;
        zoomByNotches(zoomed, 1.0f);
        QVERIFY(std::abs(zoomed.distance - level.distance / 1.1f) < 1e-5f);
        zoomByNotches(zoomed, -1.0f);
        QVERIFY(std::abs(zoomed.distance - level.distance) < 1e-5f);
        Camera keyed = level;
        applyCameraKey(keyed, CameraKey::Right);
        QCOMPARE(keyed.yawDegrees, 5.0f);
    }

    void recentFilesAreOrderedUniqueAndBounded()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
        RecentFiles recent(settings, "materials");
        for (int i = 0; i < 15; ++i)
            recent.add(QString("/m/%1.json").arg(i));
        recent.add("/m/12.json");
        const QStringList files = recent.files();
        QCOMPARE(files.size(), RecentFiles::kMaxRecentFiles);
        QCOMPARE(files.first(), QString("/m/12.json"));
        QCOMPARE(files.count("/m/12.json"), 1);
        QCOMPARE(files.at(1), QString("/m/14.json"));
        // A second list in the same file is independent, and a fresh reader sees what was stored.
        QSettings reread(dir.filePath("s.ini"), QSettings::IniFormat);
        QCOMPARE(RecentFiles(reread, "materials").files(), files);
        QVERIFY(RecentFiles(reread, "models").files().isEmpty());
    }

    void sceneSettingsRoundTripAndRejectGarbage()
    {
        QTemporaryDir dir;
        SceneDescription scene;
        scene.environment.rotationDegrees = 123.0f;
        scene.environment.background = BackgroundMode::SolidColor;
        scene.environment.backgroundColor = {0.1f, 0.2f, 0.3f};
        scene.display.tonemapper = Tonemapper::Hable;
        scene.display.exposureEV = -1.5f;
        scene.light.position = {-1.0f, 4.0f, 0.5f};
        scene.light.enabled = false;
        scene.objects.showPlane = true;
        {
            QSettings s(dir.filePath("s.ini"), QSettings::IniFormat);
            saveSceneSettings(s, scene);
        }
        QSettings s(dir.filePath("s.ini"), QSettings::IniFormat);
        SceneDescription restored;
        restoreSceneSettings(s, restored);
        QVERIFY(restored.environment == scene.environment);
        QVERIFY(restored.display == scene.display);
        QVERIFY(restored.light == scene.light);
        QVERIFY(restored.objects == scene.objects);

        s.setValue("display/tonemapper", 999);
        s.setValue("environment/exposure", "nan");
        s.setValue("light/color", "1 2");
        SceneDescription guarded;
        restoreSceneSettings(s, guarded);
        QCOMPARE(guarded.display.tonemapper, Tonemapper::PbrNeutral); // the default, not 999
        QCOMPARE(guarded.environment.exposureEV, 0.0f);
        QVERIFY(guarded.light.color == glm::vec3(1.0f));
    }
};

QTEST_MAIN(DocumentTest)
#include "test_document.moc"
