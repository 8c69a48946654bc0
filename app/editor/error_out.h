#pragma once
// The editor's file operations return false with "<file>: <reason>" in an optional out-parameter.

#include <QString>

namespace lookbench::editor {

inline bool failWith(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

} // namespace lookbench::editor
