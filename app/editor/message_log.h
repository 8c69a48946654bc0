#pragma once
// View > Messages: every status-bar message with the time it came, errors in red, so a message the
// status bar has cleared can still be read (and copied) later.

#include <QDateTime>
#include <QWidget>

#include <vector>

class QPlainTextEdit;

namespace lookbench::editor {

class MessageLog : public QWidget {
    Q_OBJECT
public:
    // How long the status bar shows a message before it clears (the next message replaces it sooner).
    static constexpr int kErrorShownMs = 8000;
    static constexpr int kNoteShownMs = 5000;
    static constexpr size_t kKept = 1000; // the oldest go first

    explicit MessageLog(QWidget* parent = nullptr);

    struct Entry {
        QDateTime time;
        QString text;
        bool error = false;
    };
    void add(const QString& text, bool error);
    const std::vector<Entry>& entries() const { return m_entries; }
    void clear();
    // "hh:mm:ss  error: text" or "hh:mm:ss  text", as each line shows.
    static QString lineOf(const Entry& entry);

private:
    QPlainTextEdit* m_view;
    std::vector<Entry> m_entries;
};

} // namespace lookbench::editor
