#pragma once
// Hosts the renderer. It only forwards to it inside initializeGL / resizeGL / paintGL (and, for
// bakes, exports and map previews, inside makeCurrent/doneCurrent) and never calls GL itself;
// update() is called only when the document changed, so an idle editor draws nothing.
// Mouse: left drag orbits, middle (or Shift+left) drag pans, right drag or the wheel zooms,
// Ctrl+left drag moves the point light in the view plane, Shift+right drag rotates the environment
// (Substance Painter's binding; one undo step per drag); in a wipe comparison a left drag near the
// divider moves it (one undo step). Keys: arrows orbit, +/- zoom,
// F frames the visible objects, Home resets the view.
// Hovering shows the pixel probe (editor/viewport/pixel_probe.h); the false-colour view shows its
// legend. While input keeps changing the scene, slow frames are drawn at a reduced resolution and one
// full frame follows when it stops (render/interactive_resolution.h). Auto-rotate orbits
// the camera on a timer only while it is on.

#include "editor/document/scene_parts.h"
#include "image/hdr_image.h"

#include "editor/viewport/pixel_probe.h"

#include <QElapsedTimer>
#include <QImage>
#include <QOpenGLWidget>
#include <QTimer>

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace lookbench {
class AbComparison;
struct RenderTarget;
class SceneRenderer;
class ShaderLibrary;
class IblBaker;
class OcioConfig;
class BackgroundBaker;
struct EnvironmentMaps;
struct ModelData;
struct BakeSettings;
struct BackgroundWorkStatus;
} // namespace lookbench

namespace lookbench::render {
struct ExportSettings; // renderer/render/tiled_export.h
class InteractiveResolution; // renderer/render/interactive_resolution.h
}

namespace lookbench::editor {

class AbSnapshot;
class CompareOverlay;
class FalseColourLegend;
class ReferenceViewController;
class SceneDocument;

// Which baked map a preview shows (IBL maps dock).
enum class IblMap { Environment, Irradiance, Prefiltered };
enum class BakeQuality { Preview, Full };

class ViewportWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit ViewportWidget(SceneDocument* document, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    int framesRendered() const { return m_framesRendered; }
    bool rendererReady() const { return m_renderer != nullptr; }
    bool hasEnvironment() const;
    // Bakes `image` in this widget's context and swaps it in; the old environment stays until then.
    // Returns "" or the error ("<name>: <reason>").
    // splitSun: the bake splits the HDRI's sun off as a directional light (issue 22, BakeSettings::splitSun).
    std::string bakeEnvironment(const HdrImage& image, const std::string& name, bool splitSun = false);
    // The same off the UI thread (in a shared context) when one could be made, else as above;
    // `done` runs on the UI thread with "" or the error, after the new maps are on screen.
    // Preview: a coarse bake (64 cube, 16 samples) to show while the full one runs behind it.
    bool bakesOffUiThread() const { return m_backgroundBaker != nullptr; }
    void bakeEnvironmentInBackground(std::shared_ptr<const HdrImage> image, const std::string& name,
                                     std::function<void(const std::string& error)> done,
                                     BakeQuality quality = BakeQuality::Full, bool splitSun = false);
    // Whether the environment on screen was baked with its sun split off (issue 22).
    bool splitSunShown() const;
    // Face size of the environment cube on screen (64 while a preview shows); 0 without one.
    int environmentSize() const;
    // How many replaced environments went back to a baker for reuse (tests).
    int recycledEnvironments() const { return m_recycledEnvironments; }
    void setModel(std::shared_ptr<const ModelData> model);
    // The OCIO config the display and OCIO texture colour spaces use (null: OcioConfig::startup()).
    void setOcioConfig(std::shared_ptr<const OcioConfig> config);

    // Renders the current scene at width x height device pixels off screen. PNG: display-encoded
    // 8-bit image; EXR: scene-linear RGB floats (rows from the top). Empty on failure.
    QImage renderDisplayImage(int width, int height);
    std::vector<float> renderHdrImage(int width, int height);
    // Exports the current scene as a PNG of any size up to 8192 x 8192, drawn in tiles with optional
    // supersampling and transparent background (render/tiled_export.h). `progress(done, total)` runs
    // between tiles, outside the GL context (the caller may process events there) and returns false
    // to cancel. Returns "" or the error ("<path>: <reason>"); a cancelled export writes nothing and
    // returns "cancelled".
    QString exportTiledPng(const QString& path, const render::ExportSettings& settings,
                           const std::function<bool(int done, int total)>& progress);
    // The last frame shown, scene-linear, at the widget's device-pixel size (rows from the top).
    std::vector<float> lastHdrFrame(int* width, int* height);

    // A lat-long preview (width x 2 wide) of one baked map at mip `lod`; empty without an environment.
    HdrImage iblMapImage(IblMap map, int lod, int width);
    int prefilterLevels() const;

    // Frames the bounds of the visible objects (F): one camera entry in the undo history.
    void frameVisible();
    // The same framing that follows an edit (a model opened, the sphere brought back): no entry of its
    // own, so Ctrl+Z undoes the edit itself.
    void frameAfterEdit();
    void resetView();       // Home: one camera entry
    void showDefaultView(); // the first view, once the viewport has its size: no entry


    // A/B comparison (View > Compare A/B): A, a snapshot of the material and the environment on
    // screen, left of the divider; B, the document, right of it (editor/viewport/ab_snapshot.h).
    AbSnapshot* abSnapshot() const { return m_ab; }
    // How often A's scene was drawn (moving the divider or editing B draws none).
    int abFramesOfA() const;

    // Pane labels and the wipe divider of a comparison (child widgets over the GL image).
    CompareOverlay* compareOverlay() const { return m_compareOverlay; }
    // Reference mode (issue 7): its View toggles, settings and live stats. While it is on, paintGL
    // draws the Monte Carlo reference (or the difference view) and keeps drawing until the cap.
    ReferenceViewController* reference() const { return m_reference; }

    // The pixel probe at `pos` (logical pixels): one texel of the last frame's HDR image, read now.
    ProbeReading probeAt(QPointF pos);
    ProbeOverlay* probeOverlay() const { return m_probe; }
    FalseColourLegend* falseColourLegend() const { return m_legend; }

    // Auto-rotate (View menu): the camera orbits the target at kAutoRotateDegreesPerSecond while on.
    static constexpr float kAutoRotateDegreesPerSecond = 20.0f;
    QAction* autoRotateAction() const { return m_autoRotateAction; }

    // Interactive resolution: frames drawn reduced and full since start, the scale of the last
    // frame (1 = full), and the budget (tests lower it to make every frame "slow").
    int reducedFrames() const { return m_reducedFrames; }
    int fullFrames() const { return m_fullFrames; }
    double lastFrameScale() const { return m_lastFrameScale; }
    // The last real-time frame's key named SAMPLED_SPECULAR_IBL (RenderOptions::sampledSpecular drew),
    // and whether that frame was drawn while input continued.
    bool lastFrameSampledSpecular() const { return m_lastFrameSampled; }
    bool lastFrameDuringInteraction() const { return m_lastFrameInteracting; }
    render::InteractiveResolution& interactiveResolution() { return *m_resolution; }
    bool interacting() const { return m_interacting; }

    // The renderer's work on its worker thread (issue 22: the ground occlusion bake; viewport_background.cpp).
    BackgroundWorkStatus backgroundWork() const;
    // Tests: runs on the worker thread at each of its notes, before the UI hears of it, so a test can
    // hold a bake there and check that frames go on meanwhile (set or clear it at any time).
    void setBackgroundNoteHook(std::function<void()> hook);

signals:
    // A background bake's progress (percent 0-100) and its end (percent -1); the status bar shows it.
    void backgroundProgress(const QString& text, int percent);
    void textureErrors(const QStringList& messages);
    // What loading a texture changed without refusing it (reduced to the GPU's limit, NaN set to 0).
    void textureNotes(const QStringList& messages);
    void renderError(const QString& message);
    void environmentChanged();
    void rendererInitialized(); // the GL context exists: bakes and exports can run

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    std::optional<Camera> framedCamera() const;
    Camera defaultView() const;
    enum class Drag { None, Orbit, Pan, Zoom, Light, Divider, Environment };
    // Input changed the scene: the interaction lasts until kSettleMs pass without another change.
    void noteInput();
    void onSettled();
    void showProbe();
    void autoRotateStep();
    void releaseRenderer();
    bool abActive() const;
    // `scene` (the document's, or its copy for a frame drawn while the user drags) into `target`: the
    // A/B split while a snapshot is taken, else the plain frame (viewport_ab.cpp).
    void renderScene(const SceneDescription& scene, const RenderTarget& target);
    void refreshAbOverlay();
    void onDocumentChanged(SceneParts parts);

    // Puts `maps` on screen; returns the maps it replaced when nothing else holds them (for a baker
    // to reuse), else nullptr.
    std::shared_ptr<EnvironmentMaps> showEnvironment(std::shared_ptr<EnvironmentMaps> maps);

    // Background work (viewport_background.cpp): frames never wait for it; exports do, through a
    // ForegroundWork for their length, so that they show the map of their own pose. It nests (an
    // export's events may render another image) and reaches the renderer through the widget, which
    // may have replaced or released it meanwhile.
    void startBackgroundWork();
    void onBackgroundWork();
    class ForegroundWork {
    public:
        explicit ForegroundWork(ViewportWidget& viewport);
        ~ForegroundWork();
        ForegroundWork(const ForegroundWork&) = delete;
        ForegroundWork& operator=(const ForegroundWork&) = delete;

    private:
        ViewportWidget& m_viewport;
    };
    int m_foregroundDepth = 0;
    int m_backgroundPercent = -1;

    SceneDocument* m_document;
    CompareOverlay* m_compareOverlay;
    AbSnapshot* m_ab;
    std::unique_ptr<AbComparison> m_abRenderer; // made with the first A/B frame
    ReferenceViewController* m_reference;
    std::unique_ptr<ShaderLibrary> m_shaders;
    std::unique_ptr<SceneRenderer> m_renderer;
    std::unique_ptr<IblBaker> m_baker;
    std::unique_ptr<BackgroundBaker> m_backgroundBaker;
    std::shared_ptr<EnvironmentMaps> m_environment; // non-const: handed back to a baker when replaced
    int m_recycledEnvironments = 0;
    std::shared_ptr<const ModelData> m_model;
    std::shared_ptr<const OcioConfig> m_ocio;
    int m_framesRendered = 0;
    std::mutex m_noteHookMutex; // the hook is called on the worker, set on the UI thread
    std::function<void()> m_backgroundNoteHook;
    Drag m_drag = Drag::None;
    QPointF m_lastMouse;
    ProbeOverlay* m_probe;
    FalseColourLegend* m_legend;
    QTimer m_probeTimer;   // the probe reads after the cursor rests, not on every move
    QPointF m_probePos;
    int m_hdrWidth = 0, m_hdrHeight = 0; // size of the last frame's HDR image (reduced or full)
    QAction* m_autoRotateAction;
    QTimer m_autoRotateTimer;
    QElapsedTimer m_autoRotateClock;
    std::unique_ptr<render::InteractiveResolution> m_resolution;
    QTimer m_settleTimer;
    bool m_interacting = false; // input continues (noteInput)
    double m_lastFrameMs = 0.0; // the last frame's time, input to pixels
    int m_reducedFrames = 0;
    int m_fullFrames = 0;
    double m_lastFrameScale = 1.0;
    bool m_lastFrameSampled = false;
    bool m_lastFrameInteracting = false;
};

} // namespace lookbench::editor
