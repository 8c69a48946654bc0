#include "editor/message_log.h"

#include <QHBoxLayout>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace lookbench::editor {

MessageLog::MessageLog(QWidget* parent) : QWidget(parent), m_view(new QPlainTextEdit(this))
{
    m_view->setReadOnly(true);
    m_view->setObjectName("messageLogText");
    m_view->setMaximumBlockCount(int(kKept));
    auto* clear = new QPushButton(tr("Clear"), this);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(clear);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_view, 1);
    layout->addLayout(buttons);
    connect(clear, &QPushButton::clicked, this, &MessageLog::clear);
}

QString MessageLog::lineOf(const Entry& entry)
{
    return entry.time.toString("hh:mm:ss") + "  " + (entry.error ? tr("error: ") : QString()) + entry.text;
}

void MessageLog::add(const QString& text, bool error)
{
    if (text.isEmpty())
        return;
    if (m_entries.size() >= kKept)
        m_entries.erase(m_entries.begin());
    m_entries.push_back({QDateTime::currentDateTime(), text, error});
    const QString line = lineOf(m_entries.back()).toHtmlEscaped();
    m_view->appendHtml(error ? QStringLiteral("<span style=\"color:#d04040\">%1</span>").arg(line) : line);
}

void MessageLog::clear()
{
    m_entries.clear();
    m_view->clear();
}

} // namespace lookbench::editor
