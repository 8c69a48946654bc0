// The editor's two documents, as an artist meets them: look changes (tonemapper, divider, HDRI, light)
// never make the material unsaved and their undo entries say "(look)"; the close prompt names exactly
// what is unsaved; a built-in preset opens as an unsaved copy and its file is never written; a look
// saved and reopened brings back its settings and its material; a material exported to glTF and
// imported back is the same material, opened unsaved.
#include "editor/document/scene_document.h"
#include "editor/main_window.h"
#include "editor/panels/environment_panel.h"
#include "editor/panels/preset_library_panel.h"
#include "material/material_json.h"
#include "support/test_support.h"

#include <QApplication>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace lookbench;
using namespace lookbench::editor;

class EditorDocumentsTest : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    std::shared_ptr<QSettings> m_settings;
    std::unique_ptr<MainWindow> m_window;
    QStringList m_prompts; // every question the close / open prompt asked
    QMessageBox::StandardButton m_answer = QMessageBox::Discard;

    SceneDocument* doc() { return m_window->document(); }
    QString undoText() { return doc()->undoStack()->undoText(); }

private slots:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_settings = std::make_shared<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
        m_window = std::make_unique<MainWindow>(nullptr, m_settings);
        m_prompts.clear();
        m_answer = QMessageBox::Discard;
        m_window->setSavePrompt([this](const QString& q) {
            m_prompts << q;
            return m_answer;
        });
    }
    void cleanup() { m_window.reset(); }

    void lookChangesLeaveTheMaterialSaved()
    {
        QVERIFY(!doc()->isMaterialModified());
        doc()->edit("Tonemapper", [](SceneDescription& s) { s.display.tonemapper = Tonemapper::AgX; });
        QCOMPARE(undoText(), QString("Tonemapper (look)"));
        doc()->edit("Move comparison divider", [](SceneDescription& s) { s.compare.divider = 0.3f; });
        doc()->edit("Environment rotation", [](SceneDescription& s) { s.environment.rotationDegrees = 90.0f; });
        doc()->edit("Move light", [](SceneDescription& s) { s.light.position = glm::vec3(-2, 1, 3); });
        QVERIFY(!doc()->isMaterialModified());
        QVERIFY(doc()->isLookModified());
        QVERIFY(!m_window->isWindowModified()); // the window's star is the material's
        doc()->edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.15f; });
        QCOMPARE(undoText(), QString("Roughness (material)"));
        QVERIFY(doc()->isMaterialModified());
        // Undoing the material edit makes the material clean again; the look stays as it was.
        doc()->undoStack()->undo();
        QVERIFY(!doc()->isMaterialModified());
        QCOMPARE(doc()->scene().display.tonemapper, Tonemapper::AgX);
        // An untitled look is kept in the session settings: closing asks nothing.
        QVERIFY(m_window->close());
        QVERIFY(m_prompts.isEmpty());
    }

    void closePromptNamesWhatIsUnsaved()
    {
        doc()->edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.15f; });
        m_answer = QMessageBox::Cancel;
        QVERIFY(!m_window->close());
        QCOMPARE(m_prompts.size(), 1);
        QVERIFY2(m_prompts[0].contains("material") && !m_prompts[0].contains("look"), qPrintable(m_prompts[0]));

        // With a look file: a look change asks about the look only.
        doc()->undoStack()->undo();
        QString error;
        QVERIFY2(m_window->saveLookAs(m_dir.filePath("studio.lookbench"), &error), qPrintable(error));
        QVERIFY(!doc()->isLookModified());
        QVERIFY(m_window->windowTitle().contains("studio.lookbench"));
        doc()->edit("Tonemapper", [](SceneDescription& s) { s.display.tonemapper = Tonemapper::Hable; });
        QVERIFY(m_window->windowTitle().contains("studio.lookbench*"));
        QVERIFY(!m_window->close());
        QCOMPARE(m_prompts.size(), 2);
        QVERIFY2(m_prompts[1].contains("look \"studio.lookbench\"") && !m_prompts[1].contains("material"),
                 qPrintable(m_prompts[1]));
        // Both unsaved: both named.
        doc()->edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.7f; });
        QVERIFY(!m_window->close());
        QVERIFY2(m_prompts[2].contains("material") && m_prompts[2].contains("look"), qPrintable(m_prompts[2]));
        // Camera moves are navigation: they never ask.
        doc()->undoStack()->undo();
        doc()->undoStack()->undo();
        Camera c = doc()->scene().camera;
        c.yawDegrees += 30.0f;
        doc()->setCamera(c);
        QVERIFY(!doc()->isModified());
        m_answer = QMessageBox::Discard;
        QVERIFY(m_window->close());
        QCOMPARE(m_prompts.size(), 3);
    }

    void builtInPresetsAreReadOnly()
    {
        const std::string gold = test::builtInPresetJson("gold");
        QVERIFY(!gold.empty());
        const std::string before = test::readFileBytes(gold);
        QVERIFY(!before.empty());
        QString error;
        QVERIFY2(m_window->openMaterial(QString::fromStdString(gold), &error), qPrintable(error));
        QVERIFY(doc()->materialPath().isEmpty());
        QVERIFY2(QString::fromStdString(doc()->scene().material.name).endsWith("(copy)"),
                 doc()->scene().material.name.c_str());
        QVERIFY(m_window->recentMaterials().isEmpty()); // the copy is not a file to reopen
        doc()->edit("Roughness", [](SceneDescription& s) { s.material.roughness = 0.6f; });
        // Saving over the preset is refused; the file is unchanged byte for byte.
        QVERIFY(!m_window->saveMaterialAs(QString::fromStdString(gold), &error));
        QVERIFY2(error.contains("read-only"), qPrintable(error));
        QVERIFY(test::readFileBytes(gold) == before);
        // Saving elsewhere works and the copy becomes that file.
        const QString mine = m_dir.filePath("my_gold.json");
        QVERIFY2(m_window->saveMaterialAs(mine, &error), qPrintable(error));
        QCOMPARE(doc()->materialPath(), QFileInfo(mine).absoluteFilePath());
        QVERIFY(!doc()->isMaterialModified());
        std::string message;
        const auto saved = loadMaterial(mine.toStdString(), &message);
        QVERIFY2(saved && saved->missingTextures.empty(), message.c_str());
        QCOMPARE(saved->material.roughness, 0.6f);
    }

    void lookRoundTripBringsBackSettingsAndMaterial()
    {
        QString error;
        const QString material = m_dir.filePath("red.json");
        doc()->edit("Base colour", [](SceneDescription& s) { s.material.baseColor = glm::vec3(0.8f, 0.1f, 0.1f); });
        QVERIFY2(m_window->saveMaterialAs(material, &error), qPrintable(error));
        doc()->edit("Tonemapper", [](SceneDescription& s) { s.display.tonemapper = Tonemapper::AgX; });
        doc()->edit("Exposure", [](SceneDescription& s) { s.display.exposureEV = 1.5f; });
        doc()->edit("Rotation", [](SceneDescription& s) { s.environment.rotationDegrees = 120.0f; });
        doc()->edit("Show plane", [](SceneDescription& s) { s.objects.showPlane = true; });
        Camera c = doc()->scene().camera;
        c.yawDegrees = 33.0f;
        doc()->setCamera(c);
        const SceneDescription saved = doc()->scene();
        const QString look = m_dir.filePath("red.lookbench");
        QVERIFY2(m_window->saveLookAs(look, &error), qPrintable(error));

        // A new window with the default scene opens the look, and its material with it.
        m_window = std::make_unique<MainWindow>(nullptr, std::make_shared<QSettings>(m_dir.filePath("other.ini"),
                                                                                      QSettings::IniFormat));
        m_window->setSavePrompt([](const QString&) { return QMessageBox::Discard; });
        QVERIFY2(m_window->openLook(look, &error), qPrintable(error));
        QVERIFY(doc()->scene() == saved);
        QCOMPARE(doc()->lookPath(), QFileInfo(look).absoluteFilePath());
        QCOMPARE(doc()->materialPath(), QFileInfo(material).absoluteFilePath());
        QVERIFY(!doc()->isModified());
    }

    void failedHdriJoinsNoList()
    {
        const std::string before = doc()->scene().environment.hdriPath;
        const int items = m_window->environmentPanel()->hdriBox()->count();
        const QString bad = m_dir.filePath("broken.exr");
        test::writeTextFile(bad.toStdString(), "not an EXR");
        m_window->openHdri(bad);
        QTRY_VERIFY_WITH_TIMEOUT(doc()->scene().environment.hdriPath == before, 30000);
        QCOMPARE(m_window->environmentPanel()->hdriBox()->count(), items);
        QCOMPARE(m_window->environmentPanel()->hdriBox()->findData(QFileInfo(bad).absoluteFilePath()), -1);
        QVERIFY(!m_settings->value("recent/hdris").toStringList().contains(QFileInfo(bad).absoluteFilePath()));
        // The edit that chose it is undone, so it is redoable, not lost.
        QVERIFY(doc()->undoStack()->canRedo());
    }

    void exportedMaterialImportsBackUnsaved()
    {
        QString error;
        doc()->edit("Metallic", [](SceneDescription& s) {
            s.material.name = "Copper";
            s.material.metallic = 1.0f;
            s.material.roughness = 0.3f;
            s.material.baseColor = glm::vec3(0.95f, 0.64f, 0.54f);
        });
        const Material exported = doc()->scene().material;
        QVERIFY2(m_window->exportMaterialTo(m_dir.filePath("copper.gltf"), &error), qPrintable(error));
        QVERIFY2(m_window->exportMaterialTo(m_dir.filePath("copper.zip"), &error), qPrintable(error));
        QVERIFY(QFileInfo::exists(m_dir.filePath("copper.bin")));
        doc()->undoStack()->undo();
        for (const char* file : {"copper.gltf", "copper.zip"}) {
            QVERIFY2(m_window->importMaterialFrom(m_dir.filePath(file), 0, &error), qPrintable(error));
            const Material& m = doc()->scene().material;
            QCOMPARE(QString::fromStdString(m.name), QString("Copper"));
            QVERIFY(test::near(m.metallic, exported.metallic, 1e-6f) && test::near(m.roughness, exported.roughness, 1e-6f));
            QVERIFY2(test::near(m.baseColor, exported.baseColor, 1e-6f), test::str(m.baseColor));
            QVERIFY(doc()->materialPath().isEmpty());
        }
        // Dropped on the Presets dock, an archive imports too.
        doc()->edit("Rename", [](SceneDescription& s) { s.material.name = "Other"; });
        auto* presets = m_window->findChild<PresetLibraryPanel*>();
        QVERIFY(presets);
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(m_dir.filePath("copper.zip"))});
        QDragEnterEvent enter(QPoint(5, 5), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(presets, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(5, 5), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(presets, &drop);
        QVERIFY(drop.isAccepted());
        QCOMPARE(QString::fromStdString(doc()->scene().material.name), QString("Copper"));
        // A missing file: an error naming it, the material unchanged.
        QVERIFY(!m_window->importMaterialFrom(m_dir.filePath("none.gltf"), 0, &error));
        QVERIFY2(error.contains("none.gltf"), qPrintable(error));
        QCOMPARE(QString::fromStdString(doc()->scene().material.name), QString("Copper"));
    }
};

QTEST_MAIN(EditorDocumentsTest)
#include "test_editor_documents.moc"
