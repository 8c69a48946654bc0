#include "editor/presets/save_preset_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>

namespace lookbench::editor {

SavePresetDialog::SavePresetDialog(const QString& name, const PresetMetadata& metadata, QWidget* parent)
    : QDialog(parent), m_name(new QLineEdit(this)), m_description(new QLineEdit(this)),
      m_category(new QLineEdit(this)), m_tags(new QLineEdit(this))
{
    setWindowTitle(tr("Save as preset"));
    QString shown = name;
    if (const QString copy = tr(" (copy)"); shown.endsWith(copy))
        shown.chop(copy.size());
    m_name->setText(shown);
    m_description->setText(QString::fromStdString(metadata.description));
    m_category->setText(QString::fromStdString(metadata.category));
    QStringList tags;
    for (const std::string& t : metadata.tags)
        tags << QString::fromStdString(t);
    m_tags->setText(tags.join(", "));
    m_tags->setPlaceholderText(tr("comma-separated, e.g. metal, warm"));
    auto* form = new QFormLayout(this);
    form->addRow(tr("Name"), m_name);
    form->addRow(tr("Description"), m_description);
    form->addRow(tr("Category"), m_category);
    form->addRow(tr("Tags"), m_tags);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_name, &QLineEdit::textChanged, this, [buttons](const QString& text) {
        buttons->button(QDialogButtonBox::Save)->setEnabled(!text.trimmed().isEmpty());
    });
    buttons->button(QDialogButtonBox::Save)->setEnabled(!shown.trimmed().isEmpty());
}

QString SavePresetDialog::name() const
{
    return m_name->text().trimmed();
}

PresetMetadata SavePresetDialog::metadata() const
{
    PresetMetadata m;
    m.description = m_description->text().trimmed().toStdString();
    m.category = m_category->text().trimmed().toStdString();
    m.tags = parseTags(m_tags->text());
    return m;
}

std::vector<std::string> SavePresetDialog::parseTags(const QString& text)
{
    std::vector<std::string> tags;
    for (const QString& part : text.split(',', Qt::SkipEmptyParts))
        if (const QString tag = part.trimmed(); !tag.isEmpty())
            tags.push_back(tag.toStdString());
    return tags;
}

} // namespace lookbench::editor
