#pragma once
// The viewport's reference mode (issue 7) on the editor side: the two View toggles ("Reference
// (Monte Carlo)", "Difference vs reference"), the settings, and the ReferenceRenderer the viewport
// draws with while one is on. The viewport calls create / render / release inside its GL context;
// nothing here issues GL itself. Frames keep coming only while the accumulation is below its cap:
// once converged the viewport is idle again until the scene changes (render on demand).

#include "render/reference_renderer.h"

#include <QObject>

#include <memory>

class QAction;
class QWidget;

namespace lookbench::editor {

class ReferenceOverlay;

enum class ReferenceMode { Off, Reference, Difference };

class ReferenceViewController : public QObject {
    Q_OBJECT
public:
    // The overlay (stats line, heat scale) is made a child of `viewport`.
    explicit ReferenceViewController(QWidget* viewport);
    ~ReferenceViewController() override;

    // Checkable, mutually exclusive, both unchecked = off. Shortcuts R and D.
    QAction* referenceAction() const { return m_referenceAction; }
    QAction* differenceAction() const { return m_differenceAction; }

    ReferenceMode mode() const { return m_mode; }
    void setMode(ReferenceMode mode);
    bool active() const { return m_mode != ReferenceMode::Off; }
    // Samples per frame, cap and heat-map range (the view follows the mode).
    void setSettings(const ReferenceSettings& settings);
    const ReferenceSettings& settings() const { return m_settings; }
    // What the renderer gets: those, the view the mode shows and the editor's frame budget.
    ReferenceSettings effectiveSettings() const;
    ReferenceStats stats() const;
    ReferenceOverlay* overlay() const { return m_overlay; }

    // Inside the viewport's context.
    void create(ShaderLibrary& shaders, SceneRenderer& renderer);
    void release();
    // Draws the reference (or the difference) frame; true while more frames should follow.
    bool render(const SceneDescription& scene, const RenderTarget& target);
    // The reference mean at a pixel of the last render() (x from the left, y from the top).
    glm::vec3 readTexel(int x, int rowFromTop) const;
    // Re-places the overlay (after a resize).
    void syncOverlay();

signals:
    void modeChanged(ReferenceMode mode);
    void statsChanged(const ReferenceStats& stats);
    // The model's BVH is ready (built off the UI thread): the viewport draws the next frame.
    void frameWanted();

private:
    ReferenceMode m_mode = ReferenceMode::Off;
    ReferenceSettings m_settings;
    std::unique_ptr<ReferenceRenderer> m_renderer;
    ReferenceOverlay* m_overlay;
    QAction* m_referenceAction;
    QAction* m_differenceAction;
};

} // namespace lookbench::editor
