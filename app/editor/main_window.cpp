#include "editor/main_window.h"

#include "display/ocio_config.h"
#include "editor/camera/model_staging.h"
#include "editor/document/scene_document.h"
#include "editor/message_log.h"
#include "editor/window_geometry.h"
#include "editor/panels/display_panel.h"
#include "editor/panels/environment_panel.h"
#include "editor/panels/ibl_maps_panel.h"
#include "editor/panels/light_panel.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/object_panel.h"
#include "editor/panels/preset_library_panel.h"
#include "editor/settings/recent_files.h"
#include "editor/settings/scene_settings.h"
#include "editor/viewport/ab_snapshot.h"
#include "editor/viewport/background_work_indicator.h"
#include "editor/viewport/environment_loader.h"
#include "editor/viewport/export_image_dialog.h"
#include "editor/viewport/model_loader.h"
#include "editor/viewport/reference_view.h"
#include "editor/viewport/viewport_widget.h"
#include "scene/framing.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QToolBar>

namespace lookbench::editor {

MainWindow::MainWindow(QWidget* parent, std::shared_ptr<QSettings> settings)
    : QMainWindow(parent), m_settings(settings ? std::move(settings) : std::make_shared<QSettings>()),
      m_document(new SceneDocument(this))
{
    setAcceptDrops(true);
    // The built-in default scene: the sphere, the default material and the shipped default HDRI,
    // then whatever look-dev settings the last run left.
    SceneDescription scene;
    scene.objects.showPlane = true; // the sphere rests on the ground (issue 19)
    restoreSceneSettings(*m_settings, scene);
    scene.camera = defaultEditorCamera(scene.camera.fovYDegrees);
    m_document->reset(scene);
    m_messageLog = new MessageLog; // before the docks: they may report at once

    m_viewport = new ViewportWidget(m_document, this);
    setCentralWidget(m_viewport);
    m_environmentLoader = new EnvironmentLoader(m_document, m_viewport, this);
    m_modelLoader = new ModelLoader(m_document, m_viewport, this);
    buildDocks();
    buildMenus();

    connect(m_document, &SceneDocument::modifiedChanged, this, &MainWindow::refreshTitle);
    connect(m_document, &SceneDocument::materialPathChanged, this, &MainWindow::refreshTitle);
    connect(m_document, &SceneDocument::lookPathChanged, this, &MainWindow::refreshTitle);
    connect(m_document, &SceneDocument::changed, this, [this](SceneParts parts) {
        if (parts & ScenePart::Material)
            refreshTitle(); // the material's name is in the title
    });
    connect(m_viewport, &ViewportWidget::textureErrors, this,
            [this](const QStringList& messages) { showMessage(messages.join("; "), true); });
    connect(m_viewport, &ViewportWidget::textureNotes, this,
            [this](const QStringList& messages) { showMessage(messages.join("; "), false); });
    connect(m_viewport, &ViewportWidget::renderError, this, [this](const QString& m) { showMessage(m, true); });
    // Issue 22 (bake thread): the viewport's background bake, in the status bar while it runs.
    statusBar()->addPermanentWidget(new BackgroundWorkIndicator(m_viewport, statusBar()));
    connect(m_materialPanel, &MaterialPanel::message, this, [this](const QString& m) { showMessage(m, true); });
    connect(m_environmentLoader, &EnvironmentLoader::progress, m_environmentPanel, &EnvironmentPanel::showBakeProgress);
    connect(m_environmentLoader, &EnvironmentLoader::progress, this, [this](const QString& t) { showMessage(t, false); });
    connect(m_environmentLoader, &EnvironmentLoader::finished, m_environmentPanel, &EnvironmentPanel::showBakeFinished);
    connect(m_environmentLoader, &EnvironmentLoader::sunDetected, m_environmentPanel, &EnvironmentPanel::showSunDetection);
    connect(m_environmentLoader, &EnvironmentLoader::finished, this,
            [this](const QString& t, bool ok) { showMessage(t, !ok); });
    connect(m_modelLoader, &ModelLoader::progress, m_objectPanel, &ObjectPanel::showModelProgress);
    connect(m_modelLoader, &ModelLoader::finished, this, [this](const QString& t, bool ok) {
        m_objectPanel->showModelProgress(t, -1);
        showMessage(t, !ok);
        onModelFinished(ok);
    });
    connect(m_environmentLoader, &EnvironmentLoader::environmentReady, this, &MainWindow::onEnvironmentReady);
    connect(m_environmentLoader, &EnvironmentLoader::environmentFailed, this, &MainWindow::onEnvironmentFailed);
    connect(m_objectPanel, &ObjectPanel::cancelModelRequested, m_modelLoader, &ModelLoader::cancel);
    // Opening a model stages it (sphere aside, ground under it) in its undo step, then frames it.
    m_modelLoader->setStaging(&stageModel);
    connect(m_modelLoader, &ModelLoader::opened, m_viewport, &ViewportWidget::frameAfterEdit);
    // The sphere comes back beside the model, most likely out of the model's frame: frame both.
    connect(m_objectPanel, &ObjectPanel::shownToggled, this, [this](SceneObject object, bool shown) {
        const SceneObjects& o = m_document->scene().objects;
        if (object == SceneObject::Sphere && shown && o.showModel && !o.modelPath.empty())
            m_viewport->frameAfterEdit();
    });
    // The first view was framed for 16:9; once the viewport has its size, frame it for that, unless
    // the user has moved the camera already.
    connect(m_viewport, &ViewportWidget::rendererInitialized, this, [this] {
        const Camera first = defaultEditorCamera(m_document->scene().camera.fovYDegrees);
        if (m_document->scene().camera == first && m_document->scene().objects.modelPath.empty())
            m_viewport->showDefaultView();
    });
    connect(m_objectPanel, &ObjectPanel::openModelRequested, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open model"), {}, tr("glTF (*.gltf *.glb)"));
        if (!path.isEmpty())
            openModel(path);
    });
    connect(m_environmentPanel, &EnvironmentPanel::openHdriRequested, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open HDRI"), {},
                                                          tr("HDR images (*.exr *.hdr);;All files (*)"));
        if (!path.isEmpty())
            openHdri(path);
    });

    placeOnFirstLaunch(this); // most of the screen, centred; restoreSettings() puts back the last geometry
    compactDockPanels(this);
    narrowSideDocks(this);
    if (!m_settings->contains("window/state"))
        narrowSideDocksWhenShown(this); // a first launch: no layout of the user's to keep
    restoreSettings();
    offerRecentHdris();
    refreshTitle();
}

void MainWindow::offerRecentHdris()
{
    RecentFiles recent(*m_settings, "hdris");
    QStringList gone;
    for (const QString& path : recent.files()) {
        if (QFileInfo(path).isFile()) {
            m_environmentPanel->offerHdri(path);
        } else {
            recent.remove(path);
            gone << QFileInfo(path).fileName();
        }
    }
    if (!gone.isEmpty())
        showMessage(tr("Recent HDRIs no longer found, removed from the list: %1").arg(gone.join(", ")), false);
}

MainWindow::~MainWindow()
{
    // Children die in ~QWidget, after this object has stopped being a MainWindow. What they emit
    // while dying (a cancelled load, the viewport releasing its GL context) must not reach our slots
    // and lambdas then, so the ones that emit go first, while we are still whole.
    delete m_modelLoader;
    delete m_environmentLoader;
    delete m_viewport;
    m_document->disconnect(this);
}

QDockWidget* MainWindow::addDock(QWidget* panel, const QString& title, const QString& name, Qt::DockWidgetArea area)
{
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name); // saveState / restoreState key
    auto* scroll = new QScrollArea(dock);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    dock->setWidget(scroll);
    addDockWidget(area, dock);
    m_docks << dock;
    return dock;
}

void MainWindow::buildDocks()
{
    std::string ocioError;
    std::shared_ptr<const OcioConfig> ocio = OcioConfig::startup(&ocioError);
    m_materialPanel = new MaterialPanel(m_document);
    m_environmentPanel = new EnvironmentPanel(m_document);
    m_displayPanel = new DisplayPanel(m_document, ocio);
    m_lightPanel = new LightPanel(m_document);
    m_objectPanel = new ObjectPanel(m_document);
    m_iblPanel = new IblMapsPanel(m_viewport);
    QDockWidget* material = addDock(m_materialPanel, tr("Material"), "materialDock", Qt::RightDockWidgetArea);
    QDockWidget* environment = addDock(m_environmentPanel, tr("Environment"), "environmentDock", Qt::LeftDockWidgetArea);
    QDockWidget* display = addDock(m_displayPanel, tr("Display"), "displayDock", Qt::LeftDockWidgetArea);
    QDockWidget* light = addDock(m_lightPanel, tr("Light"), "lightDock", Qt::LeftDockWidgetArea);
    QDockWidget* object = addDock(m_objectPanel, tr("Object"), "objectDock", Qt::RightDockWidgetArea);
    QDockWidget* ibl = addDock(m_iblPanel, tr("IBL maps"), "iblDock", Qt::LeftDockWidgetArea);
    tabifyDockWidget(environment, display);
    tabifyDockWidget(display, light);
    tabifyDockWidget(light, ibl);
    environment->raise();
    tabifyDockWidget(material, object);
    // Preset library: a click, or a drop on the viewport, opens the preset as File > Open does.
    auto* presets = new PresetLibraryPanel(nullptr, PresetLibraryPanel::builtIn(), PresetLibraryPanel::defaultCacheFolder(),
                                           96, UserPresetLibrary::defaultFolder());
    connectPresetLibrary(presets);
    tabifyDockWidget(object, addDock(presets, tr("Presets"), "presetDock", Qt::RightDockWidgetArea));
    buildHdriBrowser(m_docks.back());
    connect(presets, &PresetLibraryPanel::presetApplied, this, [this](const QString& path) {
        if (maybeSave(SaveScope::Material))
            openMaterial(path);
    });
    connect(presets, &PresetLibraryPanel::message, this, [this](const QString& m) { showMessage(m, true); });
    connect(presets, &PresetLibraryPanel::importRequested, this, &MainWindow::importMaterialChoosing);
    material->raise();
    connectOcioConfig();
    // View > Messages: every status message with its time, errors kept after the status bar clears.
    QDockWidget* messages = addDock(m_messageLog, tr("Messages"), "messagesDock", Qt::BottomDockWidgetArea);
    messages->hide();
    if (!ocio)
        showMessage(tr("OCIO unavailable: %1").arg(QString::fromStdString(ocioError)), true);
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open material..."), QKeySequence::Open, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open material"), {}, tr("Material (*.json)"));
        if (!path.isEmpty() && maybeSave(SaveScope::Material))
            openMaterial(path);
    });
    m_recentMenu = file->addMenu(tr("Open &recent"));
    m_recentModelMenu = file->addMenu(tr("Open recent mo&del"));
    file->addAction(tr("&Save material"), QKeySequence::Save, this, [this] { saveMaterial(); });
    file->addAction(tr("Save material &as..."), QKeySequence::SaveAs, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save material"), m_document->materialPath(),
                                                          tr("Material (*.json)"));
        if (!path.isEmpty())
            saveMaterialAs(path);
    });
    file->addAction(tr("Save as pre&set..."), this, &MainWindow::chooseAndSaveAsPreset);
    file->addSeparator();
    file->addAction(tr("Open &look..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open look"), {}, tr("Look (*.lookbench)"));
        if (!path.isEmpty() && maybeSave(SaveScope::Look))
            openLook(path);
    });
    file->addAction(tr("Save loo&k"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_S), this, [this] { saveLook(); });
    file->addAction(tr("Save look as..."), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save look"), m_document->lookPath(),
                                                          tr("Look (*.lookbench)"));
        if (!path.isEmpty())
            saveLookAs(path);
    });
    file->addSeparator();
    QMenu* exportMenu = file->addMenu(tr("Export &material"));
    for (const auto& [label, filter] :
         {std::pair{tr("As glTF 2.0..."), tr("glTF 2.0 (*.gltf);;glTF 2.0 binary (*.glb)")},
          std::pair{tr("As MaterialX..."), tr("MaterialX 1.39 (*.mtlx)")},
          std::pair{tr("As archive..."), tr("Material archive (*.zip)")}})
        exportMenu->addAction(label, this, [this, filter] { chooseAndExportMaterial(filter); });
    exportMenu->addAction(tr("As preset folder..."), this, [this] {
        const QString path = QFileDialog::getExistingDirectory(this, tr("Export material to a folder"));
        if (!path.isEmpty())
            exportMaterialTo(path);
    });
    file->addAction(tr("&Import material..."), this, [this] { chooseAndImportMaterial(); });
    file->addSeparator();
    file->addAction(tr("Open &model..."), this, [this] { emit m_objectPanel->openModelRequested(); });
    file->addAction(tr("Open &HDRI..."), this, [this] { emit m_environmentPanel->openHdriRequested(); });
    file->addAction(tr("&Export image..."), this, [this] {
        const qreal dpr = m_viewport->devicePixelRatioF();
        ExportImageDialog dialog(int(m_viewport->width() * dpr), int(m_viewport->height() * dpr), this);
        if (dialog.exec() != QDialog::Accepted)
            return;
        QString path = dialog.path();
        const QString suffix = QFileInfo(path).suffix().toLower();
        if (suffix.isEmpty())
            path += ".png";
        else if (suffix != "png" && suffix != "exr")
            return showMessage(tr("%1: Export image writes .png or .exr, not .%2").arg(path, suffix), true);
        if (QFileInfo(path).suffix().compare("exr", Qt::CaseInsensitive) == 0) {
            exportImage(path, dialog.imageWidth(), dialog.imageHeight());
            return;
        }
        const QString error = runTiledPngExport(this, m_viewport, path, dialog.imageWidth(), dialog.imageHeight(),
                                                dialog.supersample(), dialog.transparent());
        if (error.isEmpty())
            showMessage(tr("Exported %1 (%2 x %3)").arg(path).arg(dialog.imageWidth()).arg(dialog.imageHeight()), false);
        else
            showMessage(error == tr("cancelled") ? tr("Export of %1 cancelled").arg(path) : error, error != tr("cancelled"));
    });
    file->addAction(tr("Export &comparison..."), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export comparison"), {}, tr("PNG (*.png)"));
        if (path.isEmpty())
            return;
        const qreal dpr = m_viewport->devicePixelRatioF();
        const QString asked = QInputDialog::getText(
            this, tr("Export comparison"), tr("Size in pixels (width x height)"), QLineEdit::Normal,
            QStringLiteral("%1 x %2").arg(int(m_viewport->width() * dpr)).arg(int(m_viewport->height() * dpr)));
        const QStringList parts = asked.split('x', Qt::SkipEmptyParts);
        if (asked.isEmpty())
            return;
        const int w = parts.size() == 2 ? parts[0].trimmed().toInt() : 0;
        const int h = parts.size() == 2 ? parts[1].trimmed().toInt() : 0;
        exportComparison(path, w, h); // a size that does not parse is 0 x 0, reported as outside the range
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Frame visible"), QKeySequence(Qt::Key_F), m_viewport, &ViewportWidget::frameVisible);
    view->addAction(tr("&Reset view"), QKeySequence(Qt::Key_Home), m_viewport, &ViewportWidget::resetView);
    view->addAction(m_viewport->autoRotateAction());
    view->addSeparator();
    view->addAction(m_viewport->reference()->referenceAction());
    view->addAction(m_viewport->reference()->differenceAction());
    view->addSeparator();
    // A/B comparison of two materials and two HDRIs (editor/viewport/ab_snapshot.h).
    QMenu* ab = view->addMenu(tr("Compare &A/B"));
    const AbSnapshot* snapshot = m_viewport->abSnapshot();
    for (QAction* action : {snapshot->snapshotAction(), snapshot->swapAction(), snapshot->clearAction()})
        ab->addAction(action);
    view->addSeparator();
    for (QDockWidget* dock : m_docks)
        view->addAction(dock->toggleViewAction());

    // Field of view is navigation like the orbit: it changes the camera, not the document's history.
    QToolBar* camera = addToolBar(tr("Camera"));
    camera->setObjectName("cameraToolBar");
    camera->addWidget(new QLabel(tr(" Field of view "), camera));
    auto* fov = new QDoubleSpinBox(camera);
    fov->setObjectName("fieldOfView");
    fov->setRange(5.0, 120.0);
    fov->setSuffix(tr(" deg"));
    fov->setValue(double(m_document->scene().camera.fovYDegrees));
    camera->addWidget(fov);
    connect(fov, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        Camera c = m_document->scene().camera;
        c.fovYDegrees = float(v);
        m_document->moveCamera(tr("Field of view"), c, SceneDocument::mergeKeyFor("fieldOfView"));
    });
    connect(m_document, &SceneDocument::changed, fov, [this, fov](SceneParts parts) {
        if (parts & ScenePart::Camera) { // undo, a look opened, Home
            const QSignalBlocker block(fov);
            fov->setValue(double(m_document->scene().camera.fovYDegrees));
        }
    });
    QToolBar* abBar = addToolBar(tr("Compare A/B"));
    abBar->setObjectName("abToolBar");
    for (QAction* action : {snapshot->snapshotAction(), snapshot->swapAction(), snapshot->clearAction()})
        abBar->addAction(action);
    QToolBar* reference = addToolBar(tr("Reference"));
    reference->setObjectName("referenceToolBar");
    reference->addAction(m_viewport->reference()->referenceAction());
    reference->addAction(m_viewport->reference()->differenceAction());
    refreshRecentMenu();
}

void MainWindow::refreshRecentMenu()
{
    // Files gone since they were opened are not offered: removed from the list, with a note.
    QStringList gone;
    const auto present = [&gone](RecentFiles& list) {
        QStringList kept;
        for (const QString& path : list.files()) {
            if (QFileInfo(path).isFile()) {
                kept << path;
            } else {
                list.remove(path);
                gone << QFileInfo(path).fileName();
            }
        }
        return kept;
    };
    m_recentMenu->clear();
    RecentFiles materials(*m_settings, "materials");
    for (const QString& path : present(materials))
        m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave(SaveScope::Material))
                openMaterial(path);
        })->setToolTip(path);
    m_recentMenu->setEnabled(!m_recentMenu->isEmpty());
    m_recentModelMenu->clear();
    RecentFiles models(*m_settings, "models");
    for (const QString& path : present(models))
        m_recentModelMenu->addAction(QFileInfo(path).fileName(), this, [this, path] { openModel(path); })->setToolTip(path);
    m_recentModelMenu->setEnabled(!m_recentModelMenu->isEmpty());
    if (!gone.isEmpty())
        showMessage(tr("Recent files no longer found, removed from the list: %1").arg(gone.join(", ")), false);
}

QStringList MainWindow::recentMaterials() const
{
    return RecentFiles(*m_settings, "materials").files();
}

QList<QDockWidget*> MainWindow::docks() const
{
    return m_docks;
}

void MainWindow::refreshTitle()
{
    // The material's star is Qt's [*]; the look, when it has a file, gets its own.
    const QString path = m_document->materialPath();
    QString title = path.isEmpty() ? QString::fromStdString(m_document->scene().material.name) + tr(" (unsaved)")
                                   : QFileInfo(path).fileName();
    title += "[*]";
    if (const QString look = m_document->lookPath(); !look.isEmpty())
        title += QString::fromUtf8(" \u00b7 ") + QFileInfo(look).fileName() + (m_document->isLookModified() ? "*" : "");
    setWindowTitle(title + " - Lookbench");
    setWindowModified(m_document->isMaterialModified());
}

void MainWindow::showMessage(const QString& text, bool error)
{
    // An error stays until the next message or kErrorShownMs; the log keeps it (View > Messages).
    m_messageLog->add(text, error);
    statusBar()->setStyleSheet(error ? "color: #d04040;" : QString());
    statusBar()->showMessage(text, error ? MessageLog::kErrorShownMs : MessageLog::kNoteShownMs);
}

void MainWindow::restoreSettings()
{
    restoreGeometry(m_settings->value("window/geometry").toByteArray());
    restoreState(m_settings->value("window/state").toByteArray());
}

void MainWindow::storeSettings()
{
    m_settings->setValue("window/geometry", saveGeometry());
    m_settings->setValue("window/state", saveState());
    saveSceneSettings(*m_settings, m_document->scene());
    m_settings->sync();
}

bool MainWindow::lookNeedsSaving() const
{
    // An untitled look is kept in the session settings between runs; only a look file can lose work.
    return !m_document->lookPath().isEmpty() && m_document->isLookModified();
}

bool MainWindow::maybeSave(SaveScope scope)
{
    const bool material = (scope != SaveScope::Look) && m_document->isMaterialModified();
    const bool look = (scope != SaveScope::Material) && lookNeedsSaving();
    if (!material && !look)
        return true;
    const QString materialName = QString::fromStdString(m_document->scene().material.name);
    const QString lookName = QFileInfo(m_document->lookPath()).fileName();
    const QString question =
        material && look ? tr("The material \"%1\" and the look \"%2\" have unsaved changes. Save them?").arg(materialName, lookName)
        : material       ? tr("The material \"%1\" has unsaved changes. Save them?").arg(materialName)
                         : tr("The look \"%1\" has unsaved changes. Save them?").arg(lookName);
    const auto answer = m_savePrompt ? m_savePrompt(question)
                                     : QMessageBox::question(this, tr("Unsaved changes"), question,
                                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                                             QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Save)
        return (!material || saveMaterial()) && (!look || saveLook());
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave(SaveScope::All)) {
        event->ignore();
        return;
    }
    storeSettings();
    event->accept();
}

} // namespace lookbench::editor
