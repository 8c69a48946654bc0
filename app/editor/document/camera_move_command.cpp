#include "editor/document/camera_move_command.h"

#include "editor/document/scene_document.h"

namespace lookbench::editor {

CameraMoveCommand::CameraMoveCommand(SceneDocument* document, const Camera& before, const Camera& after,
                                     const QString& text, int mergeKey, qint64 timeMs)
    : QUndoCommand(text), m_document(document), m_before(before), m_after(after), m_mergeKey(mergeKey),
      m_timeMs(timeMs)
{
}

void CameraMoveCommand::undo()
{
    m_document->setCamera(m_before);
}

void CameraMoveCommand::redo()
{
    m_document->setCamera(m_after);
}

bool CameraMoveCommand::mergeWith(const QUndoCommand* other)
{
    const auto* next = dynamic_cast<const CameraMoveCommand*>(other);
    if (!next || next->m_mergeKey != m_mergeKey || next->m_timeMs - m_timeMs > kCameraBurstMs)
        return false;
    m_after = next->m_after;
    m_timeMs = next->m_timeMs;
    if (m_after == m_before) // zoomed in and back out: no move at all
        setObsolete(true);
    return true;
}

} // namespace lookbench::editor
