#pragma once
// The editor window: viewport in the centre, one dock per concern (material, environment, display,
// light, object, IBL maps), File / Edit / View menus. Layout, recent files and look-dev settings are
// kept in QSettings between runs. Everything a menu does is also a public call, for the tests.

#include "material/material_json.h"
#include "material/preset_library.h"
#include "scene/look_file.h"

#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <memory>

class QDockWidget;
class QMenu;
class QSettings;

namespace lookbench::editor {

class DisplayPanel;
class EnvironmentLoader;
class EnvironmentPanel;
class HdriBrowserPanel;
class IblMapsPanel;
class LightPanel;
class MaterialPanel;
class MessageLog;
class ModelLoader;
class ObjectPanel;
class PresetLibraryPanel;
class SceneDocument;
class ViewportWidget;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // `settings`: where layout, recent files and look-dev settings live (null: the user's QSettings).
    explicit MainWindow(QWidget* parent = nullptr, std::shared_ptr<QSettings> settings = nullptr);
    ~MainWindow() override;

    SceneDocument* document() const { return m_document; }
    ViewportWidget* viewport() const { return m_viewport; }
    MaterialPanel* materialPanel() const { return m_materialPanel; }
    EnvironmentPanel* environmentPanel() const { return m_environmentPanel; }
    DisplayPanel* displayPanel() const { return m_displayPanel; }
    LightPanel* lightPanel() const { return m_lightPanel; }
    ObjectPanel* objectPanel() const { return m_objectPanel; }
    IblMapsPanel* iblMapsPanel() const { return m_iblPanel; }
    MessageLog* messageLog() const { return m_messageLog; } // View > Messages
    EnvironmentLoader* environmentLoader() const { return m_environmentLoader; }
    ModelLoader* modelLoader() const { return m_modelLoader; }
    QList<QDockWidget*> docks() const;
    PresetLibraryPanel* presetLibraryPanel() const { return m_presetPanel; }
    HdriBrowserPanel* hdriBrowser() const { return m_hdriBrowser; } // View > HDRIs
    QDockWidget* hdriBrowserDock() const { return m_hdriBrowserDock; }

    // File operations; each returns false and sets *error ("<file>: <reason>") on failure, which is
    // also shown in the status bar.
    bool openMaterial(const QString& path, QString* error = nullptr);
    bool saveMaterial(QString* error = nullptr); // to the current path; Save As when there is none
    bool saveMaterialAs(const QString& path, QString* error = nullptr);
    // The look (.lookbench): everything but the material, plus a reference to it, which opening
    // the look opens too.
    bool openLook(const QString& path, QString* error = nullptr);
    bool saveLook(QString* error = nullptr); // to the current path; Save As when there is none
    bool saveLookAs(const QString& path, QString* error = nullptr);
    // The material as OUT.gltf (glTF 2.0), OUT.zip (archive) or a folder (material.json + textures/).
    bool exportMaterialTo(const QString& path, QString* error = nullptr);
    // Material `materialIndex` of a .gltf/.glb, or an archive's, copied into the user's data folder and
    // opened as an unsaved material.
    bool importMaterialFrom(const QString& path, int materialIndex = 0, QString* error = nullptr);
    // File > Save as preset...: the material, its textures copied, into the user's preset library
    // (the Presets dock renders its thumbnail). The open document is unchanged.
    bool saveAsPreset(const QString& name, const PresetMetadata& metadata, QString* error = nullptr);
    void openModel(const QString& path);
    void openHdri(const QString& path);
    // PNG: display-encoded; EXR: scene-linear. Size in pixels.
    bool exportImage(const QString& path, int width, int height, QString* error = nullptr);
    // The comparison (Display panel > Compare) as one PNG: the panes as the viewport shows them at
    // width x height, with their labels painted in. Written atomically; fails when the comparison is off.
    bool exportComparison(const QString& path, int width, int height, QString* error = nullptr);
    // What a drop of these files onto the window does (material JSON, glTF, HDRI, image -> base colour).
    void openDroppedFiles(const QStringList& paths);
    QStringList recentMaterials() const;

    // Asked when closing (or opening another material) with unsaved changes. Default: a message box.
    using SavePrompt = std::function<QMessageBox::StandardButton(const QString& question)>;
    void setSavePrompt(SavePrompt prompt) { m_savePrompt = std::move(prompt); }

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildDocks();
    void buildMenus();
    void restoreSettings();
    void storeSettings();
    void refreshTitle();
    void refreshRecentMenu();
    void showMessage(const QString& text, bool error);
    enum class SaveScope { Material, Look, All };
    // Asks to save what `scope` covers and has unsaved changes; false: the user cancelled.
    bool maybeSave(SaveScope scope);
    bool lookNeedsSaving() const;
    void chooseAndImportMaterial(); // File > Import material: a file, then importMaterialChoosing()
    // File > Export material: a file of one of `filters` ("glTF 2.0 (*.gltf);;..."), its suffix added
    // from the chosen filter when the name has none, then exportMaterialTo().
    void chooseAndExportMaterial(const QString& filters);
    // Imports from `path`, asking which material when a glTF file has several.
    void importMaterialChoosing(const QString& path);
    void onEnvironmentReady(const QString& path);
    void onEnvironmentFailed(const QString& path);
    void onModelFinished(bool ok);
    // Offers the recent HDRIs in the Environment panel; files gone since are dropped with a note.
    void offerRecentHdris(); // File > Import material: a file, then a material when it has several
    void connectPresetLibrary(PresetLibraryPanel* panel); // main_window_presets.cpp
    // The Display panel's OCIO config to the viewport; the session's choice restored (main_window_looks.cpp).
    void connectOcioConfig();
    void chooseAndSaveAsPreset();
    void keepOpenMaterialAsCopy(const QString& jsonPath); // the open user preset is being deleted
    // The HDRI browser dock, tabbed with `besides` (main_window_hdri.cpp).
    void buildHdriBrowser(QDockWidget* besides);
    QDockWidget* addDock(QWidget* panel, const QString& title, const QString& name, Qt::DockWidgetArea area);

    std::shared_ptr<QSettings> m_settings;
    SceneDocument* m_document = nullptr;
    ViewportWidget* m_viewport = nullptr;
    MaterialPanel* m_materialPanel = nullptr;
    EnvironmentPanel* m_environmentPanel = nullptr;
    DisplayPanel* m_displayPanel = nullptr;
    LightPanel* m_lightPanel = nullptr;
    ObjectPanel* m_objectPanel = nullptr;
    IblMapsPanel* m_iblPanel = nullptr;
    MessageLog* m_messageLog = nullptr;
    EnvironmentLoader* m_environmentLoader = nullptr;
    ModelLoader* m_modelLoader = nullptr;
    PresetLibraryPanel* m_presetPanel = nullptr;
    HdriBrowserPanel* m_hdriBrowser = nullptr;
    QDockWidget* m_hdriBrowserDock = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_recentModelMenu = nullptr;
    QString m_pendingModel; // a model being opened, recent once it loads
    int m_hdriEdit = -1;    // undo index right after the HDRI edit of openHdri(), while it loads
    QList<QDockWidget*> m_docks;
    MaterialDocument m_materialFile; // keeps the file's unknown fields for the next save
    LookDocument m_lookFile;         // the same for the look
    SavePrompt m_savePrompt;
};

} // namespace lookbench::editor
