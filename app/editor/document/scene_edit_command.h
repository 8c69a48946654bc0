#pragma once
// One undoable edit of the document: the scene before and after, whole. A SceneDescription is a few
// hundred bytes of values and paths, so snapshots are simpler and safer than per-field commands, and
// texture changes (paths in the material) undo exactly like slider moves.

#include "scene/scene_description.h"

#include <QUndoCommand>

namespace lookbench::editor {

class SceneDocument;

class SceneEditCommand : public QUndoCommand {
public:
    // mergeKey > 0 with the same mergeSerial: consecutive edits fold into one step (a slider drag).
    SceneEditCommand(SceneDocument* document, SceneDescription before, SceneDescription after,
                     const QString& text, int mergeKey, int mergeSerial);

    void undo() override;
    void redo() override;
    int id() const override { return m_mergeKey > 0 ? m_mergeKey : -1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    SceneDocument* m_document;
    SceneDescription m_before;
    SceneDescription m_after;
    int m_mergeKey;
    int m_mergeSerial;
};

} // namespace lookbench::editor
