// The renderer headers bring in libepoxy, which must precede every Qt OpenGL header.
#include "ibl/ibl_baker.h"
#include "editor/viewport/background_baker.h"
#include "render/scene_renderer.h"
#include "render/tiled_export.h"
#include "render/offscreen_frame.h"
#include "render/interactive_resolution.h"
#include "render/ab_comparison.h"

#include "editor/viewport/viewport_widget.h"

#include "editor/camera/camera_input.h"
#include "editor/camera/model_staging.h"
#include "editor/document/scene_document.h"
#include "editor/viewport/ab_snapshot.h"
#include "editor/viewport/compare_overlay.h"
#include "editor/viewport/false_colour_legend.h"
#include "editor/viewport/reference_view.h"
#include "core/atomic_file.h"
#include "gltf/model_data.h"
#include "scene/camera.h"
#include "scene/framing.h"
#include "scene/transform.h"

#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace lookbench::editor {
namespace {
// Interactive bake sizes: a 256 cube and 128 prefilter bake in well under a second on llvmpipe and
// are sharper than the viewport needs for a 1 m sphere filling a quarter of the screen.
BakeSettings editorBakeSettings(BakeQuality quality, bool splitSun = false)
{
    BakeSettings s;
    s.splitSun = splitSun; // issue 22
    if (quality == BakeQuality::Preview) {
        // Shown for the moments a wide HDRI's full bake takes: coarse but lit the right way round.
        s.cubeSize = 64;
        s.prefilterSize = 64;
        s.prefilterSamples = 16;
        s.irradianceSourceSize = 16;
        return s;
    }
    s.cubeSize = 256;
    s.prefilterSize = 128;
    s.prefilterSamples = 64;
    return s;
}
} // namespace

ViewportWidget::ViewportWidget(SceneDocument* document, QWidget* parent)
    : QOpenGLWidget(parent), m_document(document), m_compareOverlay(new CompareOverlay(this)),
      m_ab(new AbSnapshot(document, [this] { return m_environment; }, this)),
      m_reference(new ReferenceViewController(this)), m_probe(new ProbeOverlay(this)),
      m_legend(new FalseColourLegend(this)), m_autoRotateAction(new QAction(tr("Auto-&rotate"), this)),
      m_resolution(std::make_unique<render::InteractiveResolution>())
{
    m_probeTimer.setSingleShot(true);
    m_probeTimer.setInterval(60);
    connect(&m_probeTimer, &QTimer::timeout, this, &ViewportWidget::showProbe);
    m_settleTimer.setSingleShot(true);
    m_settleTimer.setInterval(render::InteractiveResolution::kSettleMs);
    connect(&m_settleTimer, &QTimer::timeout, this, &ViewportWidget::onSettled);
    m_autoRotateAction->setObjectName("autoRotate");
    m_autoRotateAction->setCheckable(true);
    m_autoRotateAction->setShortcut(QKeySequence(Qt::Key_T)); // T for turntable (R is the reference view)
    m_autoRotateAction->setToolTip(tr("Orbit the camera around the subject (T)"));
    m_autoRotateTimer.setInterval(33); // ~30 steps a second; stopped (no timer at all) while off
    connect(&m_autoRotateTimer, &QTimer::timeout, this, &ViewportWidget::autoRotateStep);
    connect(m_autoRotateAction, &QAction::toggled, this, [this](bool on) {
        if (on) {
            m_autoRotateClock.start();
            m_autoRotateTimer.start();
        } else {
            m_autoRotateTimer.stop();
        }
    });
    connect(m_reference, &ReferenceViewController::modeChanged, this, [this] { update(); });
    connect(m_reference, &ReferenceViewController::frameWanted, this, [this] { update(); });
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true); // the cursor changes over the wipe divider
    connect(m_document, &SceneDocument::changed, this, &ViewportWidget::onDocumentChanged);
    connect(this, &ViewportWidget::environmentChanged, m_ab, [this] { m_ab->offer(m_environment); });
    connect(m_ab, &AbSnapshot::changed, this, [this] {
        refreshAbOverlay();
        update();
    });
}

ViewportWidget::~ViewportWidget()
{
    // ~QOpenGLWidget destroys the context after this object has stopped being a ViewportWidget, so
    // its aboutToBeDestroyed must not reach our member slot then: release here, while we still are.
    // The context may already be gone (aboutToBeDestroyed ran); releaseRenderer copes with both.
    if (QOpenGLContext* c = context())
        disconnect(c, nullptr, this, nullptr);
    releaseRenderer();
}

void ViewportWidget::initializeGL()
{
    // A re-parented widget gets a new context: everything is rebuilt here, released there.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewportWidget::releaseRenderer,
            Qt::UniqueConnection);
    try {
        m_shaders = std::make_unique<ShaderLibrary>();
        m_renderer = std::make_unique<SceneRenderer>(*m_shaders);
        startBackgroundWork();
        m_baker = std::make_unique<IblBaker>(*m_shaders);
        m_backgroundBaker = std::make_unique<BackgroundBaker>(context());
        if (!m_backgroundBaker->isValid())
            m_backgroundBaker.reset();
        m_renderer->setModel(m_model);
        if (m_ocio)
            m_renderer->setOcioConfig(m_ocio);
        m_reference->create(*m_shaders, *m_renderer);
        emit rendererInitialized();
    } catch (const std::exception& e) {
        m_renderer.reset();
        emit renderError(tr("The renderer could not start: %1").arg(QString::fromUtf8(e.what())));
    }
}

void ViewportWidget::resizeGL(int, int)
{
    m_compareOverlay->sync(m_document->scene());
    m_legend->sync(m_document->scene().display.view == DisplayView::FalseColour);
    m_reference->syncOverlay();
}

void ViewportWidget::paintGL()
{
    ++m_framesRendered;
    if (!m_renderer)
        return;
    const qreal dpr = devicePixelRatioF();
    const RenderTarget target{GLuint(defaultFramebufferObject()), int(std::lround(width() * dpr)),
                              int(std::lround(height() * dpr))};
    try {
        // An A/B frame is two scenes at full size (A's mostly cached), never a reduced one.
        const double scale = m_reference->active() || abActive() ? 1.0 : m_resolution->scaleFor(interacting());
        QElapsedTimer clock;
        clock.start();
        // While the user drags, the specular lobe takes the split sum's one lookup; the frame that
        // follows when input stops samples it, as the document asks.
        const bool fastSpecular = interacting() && m_document->scene().options.sampledSpecular;
        std::optional<SceneDescription> interactive;
        if (fastSpecular) {
            interactive = m_document->scene();
            interactive->options.sampledSpecular = false;
        }
        const SceneDescription& scene = interactive ? *interactive : m_document->scene();
        if (scale < 1.0) {
            render::renderReducedFrame(*m_renderer, scene, target, scale, &m_hdrWidth, &m_hdrHeight);
        } else if (!m_reference->active()) {
            renderScene(scene, target);
            m_hdrWidth = target.width;
            m_hdrHeight = target.height;
        } else {
            m_hdrWidth = target.width; // the probe reads the reference mean at the target's size
            m_hdrHeight = target.height;
            if (m_reference->render(m_document->scene(), target))
                update(); // accumulating: the next frame adds samples (none once the cap is reached)
        }
        if (!m_reference->active()) {
            render::finishGpuWork(); // input to pixels: the frame's time includes the GPU's work
            const double ms = double(clock.nsecsElapsed()) * 1e-6;
            m_lastFrameMs = ms;
            m_lastFrameSampled = m_renderer->lastFrame().shaderKey.find("SAMPLED_SPECULAR_IBL") != std::string::npos;
            m_lastFrameInteracting = interacting();
            // Only frames drawn as a drag draws them (with the lookup) size the next drag's frames.
            if (scale < 1.0)
                m_resolution->recordReducedFrame(ms, scale);
            else if (!m_lastFrameSampled)
                m_resolution->recordFullFrame(ms);
            m_lastFrameScale = scale;
            ++(scale < 1.0 ? m_reducedFrames : m_fullFrames);
        }
    } catch (const std::exception& e) {
        emit renderError(QString::fromUtf8(e.what()));
        return;
    }
    onBackgroundWork(); // a bake this frame asked for shows its progress at once
    if (const std::vector<std::string> notes = m_renderer->takeTextureNotes(); !notes.empty()) {
        QStringList messages;
        for (const auto& n : notes)
            messages << QString::fromStdString(n);
        emit textureNotes(messages);
    }
    const std::vector<std::string> errors = m_renderer->takeTextureErrors();
    if (!errors.empty()) {
        QStringList messages;
        for (const auto& e : errors)
            messages << QString::fromStdString(e);
        emit textureErrors(messages);
    }
}

void ViewportWidget::releaseRenderer()
{
    // First: it waits for a running bake and frees its objects in its own context.
    m_backgroundBaker.reset();
    if (!m_renderer && !m_environment && !m_baker && !m_ab->maps())
        return;
    // GL objects die with the renderer and the maps: their context must be current.
    const bool current = context() && context()->isValid();
    if (current)
        makeCurrent();
    if (auto* r = m_renderer.get()) {
        r->setEnvironment(nullptr);
        r->setModel(nullptr);
    }
    m_reference->release();
    m_ab->releaseMaps();
    m_abRenderer.reset();
    m_renderer.reset();
    m_baker.reset();
    m_environment.reset();
    m_shaders.reset();
    if (current)
        doneCurrent();
}

void ViewportWidget::bakeEnvironmentInBackground(std::shared_ptr<const HdrImage> image, const std::string& name,
                                                 std::function<void(const std::string& error)> done,
                                                 BakeQuality quality, bool splitSun)
{
    if (!m_backgroundBaker) {
        done(bakeEnvironment(*image, name, splitSun));
        return;
    }
    m_backgroundBaker->bake(std::move(image), editorBakeSettings(quality, splitSun),
                            [this, name, done](std::shared_ptr<EnvironmentMaps> maps, const std::string& error) {
                                if (!error.empty() || !m_renderer) {
                                    done(error.empty() ? name + ": the viewport has no GL context" : name + ": bake failed: " + error);
                                    return;
                                }
                                maps->sourceName = name;
                                makeCurrent(); // the replaced maps are released here, in the share group
                                // The bake context reuses the replaced textures after the frames
                                // queued here have read them.
                                if (auto replaced = showEnvironment(std::move(maps)))
                                    m_backgroundBaker->recycle(
                                        std::move(replaced),
                                        std::make_shared<gl::GpuFence>(gl::GpuFence::afterQueuedWork()));
                                doneCurrent();
                                update();
                                emit environmentChanged();
                                done({});
                            });
}

std::shared_ptr<EnvironmentMaps> ViewportWidget::showEnvironment(std::shared_ptr<EnvironmentMaps> maps)
{
    std::shared_ptr<EnvironmentMaps> replaced = std::exchange(m_environment, std::move(maps));
    m_renderer->setEnvironment(m_environment);
    // Only maps nothing else holds (the renderer has let go) may be written into again.
    if (!replaced || replaced.use_count() != 1)
        return nullptr;
    ++m_recycledEnvironments;
    return replaced;
}

bool ViewportWidget::hasEnvironment() const
{
    return m_environment && m_environment->valid();
}

bool ViewportWidget::splitSunShown() const
{
    return hasEnvironment() && m_environment->sun.present;
}

int ViewportWidget::environmentSize() const
{
    return hasEnvironment() ? m_environment->environmentSize : 0;
}

std::string ViewportWidget::bakeEnvironment(const HdrImage& image, const std::string& name, bool splitSun)
{
    if (!m_baker)
        return name + ": the viewport has no GL context yet";
    makeCurrent();
    std::string error;
    try {
        auto maps = std::make_shared<EnvironmentMaps>(m_baker->bake(image, editorBakeSettings(BakeQuality::Full, splitSun)));
        maps->sourceName = name;
        // Same context, in order: the next bake here writes into them after this frame's reads.
        if (auto replaced = showEnvironment(std::move(maps)))
            m_baker->recycle(std::move(*replaced));
    } catch (const std::exception& e) {
        error = name + ": bake failed: " + e.what();
    }
    doneCurrent();
    if (error.empty()) {
        update();
        emit environmentChanged();
    }
    return error;
}

void ViewportWidget::setOcioConfig(std::shared_ptr<const OcioConfig> config)
{
    m_ocio = std::move(config);
    if (m_renderer) {
        makeCurrent(); // the display pass releases the old config's LUT textures
        m_renderer->setOcioConfig(m_ocio);
        if (m_abRenderer)
            m_abRenderer->setOcioConfig(m_ocio);
        doneCurrent();
    }
    update();
}

void ViewportWidget::setModel(std::shared_ptr<const ModelData> model)
{
    m_model = std::move(model);
    if (m_renderer) {
        makeCurrent();
        m_renderer->setModel(m_model);
        doneCurrent();
    }
    update();
}

QImage ViewportWidget::renderDisplayImage(int width, int height)
{
    if (!m_renderer || width <= 0 || height <= 0)
        return {};
    makeCurrent();
    const ForegroundWork wait(*this); // the map of this pose, not the one on screen
    QImage image;
    {
        // Qt's own FBO wrapper: the app never issues GL calls itself.
        QOpenGLFramebufferObject fbo(width, height, QOpenGLFramebufferObject::NoAttachment);
        renderScene(m_document->scene(), RenderTarget{fbo.handle(), width, height});
        // The renderer binds framebuffers behind Qt's back, so Qt's idea of the bound one is stale:
        // bind ours through Qt before reading it back.
        fbo.bind();
        image = fbo.toImage().convertToFormat(QImage::Format_RGB888);
        fbo.release();
    }
    doneCurrent();
    update(); // the renderer's targets were resized for the export; the viewport redraws at its size
    return image;
}

std::vector<float> ViewportWidget::renderHdrImage(int width, int height)
{
    if (!m_renderer || width <= 0 || height <= 0)
        return {};
    makeCurrent();
    const ForegroundWork wait(*this); // the map of this pose, not the one on screen
    std::vector<float> pixels;
    {
        QOpenGLFramebufferObject fbo(width, height, QOpenGLFramebufferObject::NoAttachment);
        m_renderer->render(m_document->scene(), RenderTarget{fbo.handle(), width, height});
        pixels = m_renderer->readHdrPixels(nullptr, nullptr);
    }
    doneCurrent();
    update();
    return pixels;
}

QString ViewportWidget::exportTiledPng(const QString& path, const render::ExportSettings& settings,
                                       const std::function<bool(int done, int total)>& progress)
{
    if (!m_renderer)
        return tr("%1: the viewport has no GL context yet").arg(path);
    if (const std::string why = checkOutputFile(path.toStdString()); !why.empty())
        return tr("%1: %2").arg(path, QString::fromStdString(why));
    const ForegroundWork wait(*this); // every tile shows the map of this pose
    makeCurrent();
    auto image = std::make_unique<render::TiledExport>(*m_renderer, m_document->scene(), settings);
    doneCurrent();
    bool cancelled = !progress(0, image->tileCount());
    while (!cancelled && !image->finished()) {
        makeCurrent(); // events between tiles may have drawn the viewport or used another context
        image->renderNextTile();
        doneCurrent();
        cancelled = !progress(image->tilesDone(), image->tileCount());
    }
    QString error;
    if (cancelled)
        error = tr("cancelled");
    else if (!image->error().empty())
        error = tr("%1: %2").arg(path, QString::fromStdString(image->error()));
    else if (const std::string e = image->writePng(path.toStdString()); !e.empty())
        error = QString::fromStdString(e);
    makeCurrent(); // the export's GL objects go in this context
    image.reset();
    doneCurrent();
    update(); // the renderer's targets were resized for the tiles; the viewport redraws at its size
    return error;
}

std::vector<float> ViewportWidget::lastHdrFrame(int* width, int* height)
{
    if (!m_renderer)
        return {};
    makeCurrent();
    if (m_lastFrameScale < 1.0 || (m_document->scene().options.sampledSpecular && !m_lastFrameSampled)) {
        // A reduced interactive frame, or one drawn with the lookup during a drag: the settled frame at
        // the widget's size is the one it stands for.
        const qreal dpr = devicePixelRatioF();
        m_hdrWidth = int(std::lround(this->width() * dpr));
        m_hdrHeight = int(std::lround(this->height() * dpr));
        m_renderer->renderHdrOnly(m_document->scene(), m_hdrWidth, m_hdrHeight, false);
    }
    std::vector<float> pixels = m_renderer->readHdrPixels(width, height);
    doneCurrent();
    return pixels;
}

HdrImage ViewportWidget::iblMapImage(IblMap map, int lod, int width)
{
    if (!m_baker || !hasEnvironment())
        return {};
    const GLuint cube = map == IblMap::Environment  ? m_environment->environment.id()
                        : map == IblMap::Irradiance ? m_environment->irradiance.id()
                                                    : m_environment->prefiltered.id();
    const int maxLod = map == IblMap::Prefiltered ? m_environment->prefilterLevels - 1 : 0;
    makeCurrent();
    HdrImage image = m_baker->cubeToLatLong(cube, std::clamp(lod, 0, std::max(maxLod, 0)), width, width / 2);
    doneCurrent();
    return image;
}

int ViewportWidget::prefilterLevels() const
{
    return m_environment ? m_environment->prefilterLevels : 0;
}

std::optional<Camera> ViewportWidget::framedCamera() const
{
    // The shown sphere and model fill kFrameFill of the view; the ground is the stage (scene/framing.h).
    const SceneDescription& s = m_document->scene();
    const std::optional<Box> subject = subjectBounds(s.objects, modelWorldBox(s.objects, m_model.get()));
    if (!subject)
        return std::nullopt; // nothing shown, nothing to frame
    Camera c = s.camera;
    frameToFill(c, *subject, float(width()) / float(std::max(height(), 1)));
    return c;
}

void ViewportWidget::frameVisible()
{
    if (const std::optional<Camera> c = framedCamera())
        m_document->moveCamera(tr("Frame visible"), *c);
}

void ViewportWidget::frameAfterEdit()
{
    if (const std::optional<Camera> c = framedCamera())
        m_document->setCamera(*c);
}

Camera ViewportWidget::defaultView() const
{
    return defaultEditorCamera(m_document->scene().camera.fovYDegrees, float(width()) / float(std::max(height(), 1)));
}

void ViewportWidget::resetView()
{
    m_document->moveCamera(tr("Reset view"), defaultView());
}

void ViewportWidget::showDefaultView()
{
    m_document->setCamera(defaultView());
}

void ViewportWidget::onDocumentChanged(SceneParts parts)
{
    if (abActive())
        refreshAbOverlay(); // B's label names the document's material and HDRI
    if (parts & ScenePart::Display) {
        m_compareOverlay->sync(m_document->scene());
        m_legend->sync(m_document->scene().display.view == DisplayView::FalseColour);
    }
    noteInput();
    update();
}

void ViewportWidget::mousePressEvent(QMouseEvent* event)
{
    m_lastMouse = event->position();
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const bool ctrl = event->modifiers() & Qt::ControlModifier;
    if (event->button() == Qt::LeftButton && !ctrl && !shift &&
        m_compareOverlay->nearDivider(m_document->scene(), event->position()))
        m_drag = Drag::Divider;
    else if (event->button() == Qt::LeftButton)
        m_drag = ctrl ? Drag::Light : shift ? Drag::Pan : Drag::Orbit;
    else if (event->button() == Qt::RightButton && shift)
        m_drag = Drag::Environment;
    else if (event->button() == Qt::MiddleButton)
        m_drag = Drag::Pan;
    else if (event->button() == Qt::RightButton)
        m_drag = Drag::Zoom;
    if (m_drag == Drag::Orbit || m_drag == Drag::Pan || m_drag == Drag::Zoom)
        m_document->beginCameraGesture(); // the whole drag is one undo entry
    event->accept();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event)
{
    if (m_drag == Drag::None) {
        if (m_compareOverlay->nearDivider(m_document->scene(), event->position()))
            setCursor(Qt::SplitHCursor);
        else
            unsetCursor();
        m_probePos = event->position();
        m_probeTimer.start();
        return;
    }
    if (m_drag == Drag::Environment) {
        // Half a degree per pixel: a drag across a 720 px viewport turns the sky once; the sky
        // follows the cursor (dragging right turns it right).
        const float degrees = float(event->position().x() - m_lastMouse.x()) * 0.5f;
        m_lastMouse = event->position();
        m_document->edit(tr("Rotate environment"),
                         [&](SceneDescription& d) {
                             const float turned = std::fmod(d.environment.rotationDegrees + degrees + 180.0f, 360.0f);
                             d.environment.rotationDegrees = (turned < 0.0f ? turned + 360.0f : turned) - 180.0f;
                         },
                         SceneDocument::mergeKeyFor("environmentDrag"));
        return;
    }
    if (m_drag == Drag::Divider) {
        const float divider = std::clamp(float(event->position().x() / std::max(width(), 1)), 0.0f, 1.0f);
        m_document->edit(tr("Move comparison divider"), [&](SceneDescription& d) { d.compare.divider = divider; },
                         SceneDocument::mergeKeyFor("compareDivider"));
        return;
    }
    const QPointF delta = event->position() - m_lastMouse;
    m_lastMouse = event->position();
    Camera c = m_document->scene().camera;
    switch (m_drag) {
    case Drag::Orbit: orbitByPixels(c, float(delta.x()), float(delta.y())); break;
    case Drag::Pan: panByPixels(c, float(delta.x()), float(delta.y()), float(width()), float(height())); break;
    case Drag::Zoom: zoomByNotches(c, float(-delta.y()) / 40.0f); break;
    case Drag::Light: {
        // Move the light like a pan moves the target, but the other way: it follows the cursor.
        Camera probe = c;
        probe.target = glm::vec3(0.0f);
        probe.distance = glm::length(m_document->scene().light.position - cameraPosition(c));
        panByPixels(probe, float(delta.x()), float(delta.y()), float(width()), float(height()));
        const glm::vec3 move = -probe.target;
        m_document->edit(tr("Move light"), [&](SceneDescription& d) { d.light.position += move; },
                         SceneDocument::mergeKeyFor("lightDrag"));
        return;
    }
    case Drag::None:
    case Drag::Divider:
    case Drag::Environment: return;
    }
    m_document->setCamera(c);
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent*)
{
    if (m_drag == Drag::Light || m_drag == Drag::Divider || m_drag == Drag::Environment)
        m_document->endMerge();
    if (m_drag == Drag::Orbit || m_drag == Drag::Pan || m_drag == Drag::Zoom)
        m_document->endCameraGesture(m_drag == Drag::Orbit ? tr("Orbit camera")
                                     : m_drag == Drag::Pan ? tr("Pan camera")
                                                           : tr("Zoom camera"));
    m_drag = Drag::None;
}

void ViewportWidget::wheelEvent(QWheelEvent* event)
{
    Camera c = m_document->scene().camera;
    zoomByNotches(c, float(event->angleDelta().y()) / 120.0f);
    m_document->moveCamera(tr("Zoom camera"), c, SceneDocument::mergeKeyFor("wheelZoom")); // a burst is one entry
    event->accept();
}

void ViewportWidget::keyPressEvent(QKeyEvent* event)
{
    Camera c = m_document->scene().camera;
    switch (event->key()) {
    case Qt::Key_Left: applyCameraKey(c, CameraKey::Left); break;
    case Qt::Key_Right: applyCameraKey(c, CameraKey::Right); break;
    case Qt::Key_Up: applyCameraKey(c, CameraKey::Up); break;
    case Qt::Key_Down: applyCameraKey(c, CameraKey::Down); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: applyCameraKey(c, CameraKey::ZoomIn); break;
    case Qt::Key_Minus: applyCameraKey(c, CameraKey::ZoomOut); break;
    case Qt::Key_F: frameVisible(); return;
    case Qt::Key_Home: resetView(); return;
    default: QOpenGLWidget::keyPressEvent(event); return;
    }
    const bool zoom = event->key() == Qt::Key_Plus || event->key() == Qt::Key_Equal || event->key() == Qt::Key_Minus;
    m_document->moveCamera(zoom ? tr("Zoom camera") : tr("Orbit camera"), c,
                           SceneDocument::mergeKeyFor(zoom ? "keyZoom" : "keyOrbit"));
}

} // namespace lookbench::editor
