// File > Export material as an artist uses it: the menu offers glTF (.gltf and .glb), MaterialX and an
// archive; a name typed without a suffix in the glTF dialog gets the chosen filter's (it used to become
// a folder export); a .glb and a .mtlx are written, and the .glb imports back as the same material.
#include "editor/document/scene_document.h"
#include "editor/main_window.h"
#include "support/test_support.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

using namespace lookbench;
using namespace lookbench::editor;

class ExchangeMenuTest : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;

    QMenu* exportMenu() const
    {
        for (QMenu* menu : m_window->menuBar()->findChildren<QMenu*>())
            if (menu->title() == MainWindow::tr("Export &material"))
                return menu;
        return nullptr;
    }

    // Triggers `action` and answers the file dialog it opens: `name` typed in `folder`, `filter` chosen.
    // Answered once shown and again each second it stays open (an answer given before it was ready); one
    // still open after 20 s is cancelled, so a broken dialog fails the test instead of hanging it.
    bool exportThroughDialog(QAction* action, const QString& folder, const QString& name, const QString& filter)
    {
        int ticks = 0;
        bool answered = false;
        QTimer poll;
        poll.setInterval(50);
        connect(&poll, &QTimer::timeout, this, [&] {
            auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
            if (!dialog)
                return;
            if (++ticks > 400) {
                QMetaObject::invokeMethod(dialog, "reject", Qt::QueuedConnection);
                return;
            }
            if (!dialog->isVisible() || ticks % 20 != 1) // once shown, then again each second it stays open
                return;
            answered = true;
            dialog->selectNameFilter(filter);
            dialog->selectFile(QDir(folder).filePath(name));
            QMetaObject::invokeMethod(dialog, "accept", Qt::QueuedConnection); // a protected slot
        });
        poll.start();
        action->trigger();
        poll.stop();
        return answered && ticks <= 400;
    }

  private slots:
    void initTestCase() { QApplication::setAttribute(Qt::AA_DontUseNativeDialogs); } // a dialog to answer

    void init()
    {
        QVERIFY(m_dir.isValid());
        auto settings = std::make_shared<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
        m_window = std::make_unique<MainWindow>(nullptr, settings);
        m_window->setSavePrompt([](const QString&) { return QMessageBox::Discard; });
        m_window->document()->edit("Metallic", [](SceneDescription& s) {
            s.material.name = "Copper";
            s.material.metallic = 1.0f;
            s.material.roughness = 0.3f;
            s.material.baseColor = glm::vec3(0.95f, 0.64f, 0.54f);
            s.material.parallaxScale = 0.02f;
        });
    }
    void cleanup() { m_window.reset(); }

    void theMenuOffersEveryFormat()
    {
        QMenu* menu = exportMenu();
        QVERIFY(menu);
        QStringList labels;
        for (QAction* a : menu->actions())
            labels << a->text();
        for (const char* label : {"As glTF 2.0...", "As MaterialX...", "As archive...", "As preset folder..."})
            QVERIFY2(labels.contains(label), qPrintable(labels.join(", ")));
    }

    void aBareNameTakesTheChosenFiltersSuffix()
    {
        QMenu* menu = exportMenu();
        QVERIFY(menu);
        QAction* gltf = nullptr;
        for (QAction* a : menu->actions())
            if (a->text() == "As glTF 2.0...")
                gltf = a;
        QVERIFY(gltf);
        QVERIFY(exportThroughDialog(gltf, m_dir.path(), "copper", "glTF 2.0 binary (*.glb)"));
        QVERIFY2(QFileInfo(m_dir.filePath("copper.glb")).isFile(), "no copper.glb");
        QVERIFY(!QFileInfo::exists(m_dir.filePath("copper"))); // not a folder export
        QString error;
        QVERIFY2(m_window->exportMaterialTo(m_dir.filePath("copper.mtlx"), &error), qPrintable(error));
        QVERIFY2(QFileInfo(m_dir.filePath("copper.mtlx")).isFile(), "no copper.mtlx");
        const std::string mtlxText = test::readFileBytes(m_dir.filePath("copper.mtlx").toStdString());
        QVERIFY2(mtlxText.find(R"(<input name="base_metalness" type="float" value="1.0" />)") != std::string::npos,
                 mtlxText.c_str());
        QVERIFY(mtlxText.find(R"(lookbench_parallaxScale="0.02")") != std::string::npos);
    }

    void aGlbImportsBackAsTheSameMaterial()
    {
        const Material exported = m_window->document()->scene().material;
        QString error;
        QVERIFY2(m_window->exportMaterialTo(m_dir.filePath("copper.glb"), &error), qPrintable(error));
        QVERIFY(!QFileInfo::exists(m_dir.filePath("copper.bin"))); // one file
        m_window->document()->undoStack()->undo();
        QVERIFY2(m_window->importMaterialFrom(m_dir.filePath("copper.glb"), 0, &error), qPrintable(error));
        const Material& m = m_window->document()->scene().material;
        QCOMPARE(QString::fromStdString(m.name), QString("Copper"));
        QVERIFY(test::near(m.metallic, exported.metallic) && test::near(m.roughness, exported.roughness));
        QVERIFY2(test::near(m.baseColor, exported.baseColor), test::str(m.baseColor));
        QCOMPARE(m.parallaxScale, exported.parallaxScale);
    }
};

QTEST_MAIN(ExchangeMenuTest)
#include "test_exchange_menu.moc"
