#pragma once
// File > Save as preset...: the preset's name, description and tags (comma-separated), filled in
// from the current material (a built-in's "(copy)" suffix dropped).

#include "material/preset_library.h"

#include <QDialog>

class QLineEdit;

namespace lookbench::editor {

class SavePresetDialog : public QDialog {
    Q_OBJECT
public:
    SavePresetDialog(const QString& name, const PresetMetadata& metadata, QWidget* parent = nullptr);

    QString name() const;
    PresetMetadata metadata() const;
    // "wood, warm , ,oak" -> {"wood", "warm", "oak"}
    static std::vector<std::string> parseTags(const QString& text);

private:
    QLineEdit* m_name;
    QLineEdit* m_description;
    QLineEdit* m_category;
    QLineEdit* m_tags;
};

} // namespace lookbench::editor
