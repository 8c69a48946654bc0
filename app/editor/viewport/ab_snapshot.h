#pragma once
// The A side of an A/B comparison (issue 19): Snapshot A keeps the document's material, its
// environment settings and the baked environment on screen; the document goes on as B. The viewport
// then shows A left of the divider and B right of it (render/ab_comparison.h), each labelled. Choosing
// another HDRI for B compares two environments; Swap exchanges the sides (the document takes A's
// material and environment: one undo step); Clear A ends the comparison. The snapshot is a session
// tool: it is not part of the look file or the undo history.

#include "scene/scene_description.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

class QAction;

namespace lookbench {
struct EnvironmentMaps;
}

namespace lookbench::editor {

class SceneDocument;

class AbSnapshot : public QObject {
    Q_OBJECT
public:
    // `onScreen` gives the baked environment the viewport shows now (B's, or null before the first bake).
    AbSnapshot(SceneDocument* document, std::function<std::shared_ptr<EnvironmentMaps>()> onScreen,
               QObject* parent = nullptr);

    bool active() const { return m_material.has_value(); }
    // The scene A shows: the document's `b` with A's material and environment settings.
    SceneDescription sceneA(const SceneDescription& b) const;
    const Material* material() const { return m_material ? &*m_material : nullptr; }
    std::shared_ptr<EnvironmentMaps> maps() const { return m_maps; }

    void take();  // Snapshot A: the document's material and environment become A
    void swap();  // A and B change places
    void clear(); // Clear A
    // New maps on screen: A takes them when they are of A's own HDRI and A has none of it yet, or only
    // a coarser bake (a snapshot taken while its HDRI was still baking, or showing the preview bake).
    void offer(const std::shared_ptr<EnvironmentMaps>& onScreen);
    // The viewport's GL context is going: A's maps go with it (A then shows no environment).
    void releaseMaps() { m_maps.reset(); }
    // "A  Gold  ·  studio" / "B  Gold (copy)  ·  sunset": the side, the material and the HDRI.
    QString labelA() const;
    QString labelB() const;

    QAction* snapshotAction() const { return m_snapshotAction; }
    QAction* swapAction() const { return m_swapAction; }
    QAction* clearAction() const { return m_clearAction; }

signals:
    void changed(); // taken, swapped or cleared

private:
    void refreshActions();
    SceneDocument* m_document;
    std::function<std::shared_ptr<EnvironmentMaps>()> m_onScreen;
    std::optional<Material> m_material;
    EnvironmentSettings m_environment;
    std::shared_ptr<EnvironmentMaps> m_maps;
    QAction* m_snapshotAction;
    QAction* m_swapAction;
    QAction* m_clearAction;
};

} // namespace lookbench::editor
