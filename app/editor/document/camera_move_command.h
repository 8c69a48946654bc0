#pragma once
// One undoable camera move (issue 18: Ctrl+Z after moving the camera undoes the move, never an
// earlier material edit). Only the camera changes; neither document becomes modified, since the
// camera is navigation saved with a look but never asked about. Moves with the same merge key fold
// into one entry while they follow each other within kCameraBurstMs (wheel notches, held keys).

#include "scene/scene_description.h"

#include <QUndoCommand>

namespace lookbench::editor {

class SceneDocument;

// Wheel notches or key repeats closer together than this are one zoom or orbit.
inline constexpr qint64 kCameraBurstMs = 700;

class CameraMoveCommand : public QUndoCommand {
public:
    // mergeKey > 0: folds into the previous command of the same key when `timeMs` is within the burst.
    CameraMoveCommand(SceneDocument* document, const Camera& before, const Camera& after, const QString& text,
                      int mergeKey, qint64 timeMs);

    void undo() override;
    void redo() override;
    int id() const override { return m_mergeKey > 0 ? m_mergeKey : -1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    SceneDocument* m_document;
    Camera m_before;
    Camera m_after;
    int m_mergeKey;
    qint64 m_timeMs; // of the latest move folded in
};

} // namespace lookbench::editor
