#include "editor/document/scene_edit_command.h"

#include "editor/document/scene_document.h"

namespace lookbench::editor {

SceneEditCommand::SceneEditCommand(SceneDocument* document, SceneDescription before, SceneDescription after,
                                   const QString& text, int mergeKey, int mergeSerial)
    : QUndoCommand(text), m_document(document), m_before(std::move(before)), m_after(std::move(after)),
      m_mergeKey(mergeKey), m_mergeSerial(mergeSerial)
{
}

void SceneEditCommand::undo()
{
    m_document->applySnapshot(m_before);
}

void SceneEditCommand::redo()
{
    m_document->applySnapshot(m_after);
}

bool SceneEditCommand::mergeWith(const QUndoCommand* other)
{
    const auto* next = static_cast<const SceneEditCommand*>(other);
    if (next->m_mergeKey != m_mergeKey || next->m_mergeSerial != m_mergeSerial)
        return false;
    m_after = next->m_after;
    // A drag that returns to where it started is no edit at all; QUndoStack drops obsolete commands.
    if (differingParts(m_before, m_after) == SceneParts() ||
        differingParts(m_before, m_after) == SceneParts(ScenePart::Camera))
        setObsolete(true);
    return true;
}

} // namespace lookbench::editor
