#include "editor/panels/material_panel.h"

#include "editor/document/scene_document.h"
#include "editor/panels/material_lobe_sections.h"
#include "editor/panels/material_volume_sections.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace lookbench::editor {

MaterialPanel::MaterialPanel(SceneDocument* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    auto* layout = new QVBoxLayout(this);
    auto* maps = new QGroupBox(tr("Maps"), this);
    auto* mapsLayout = new QVBoxLayout(maps);
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        if (MaterialLobeSections::isLobeSlot(TextureSlot(i)) || MaterialVolumeSections::isVolumeSlot(TextureSlot(i)))
            continue; // in its lobe's section
        auto* slotWidget = new TextureSlotWidget(TextureSlot(i), maps);
        m_slots[i] = slotWidget;
        mapsLayout->addWidget(slotWidget);
        connect(slotWidget, &TextureSlotWidget::textureChosen, this, [this](TextureSlot s, const QString& path) {
            m_document->edit(tr("Load %1 map").arg(TextureSlotWidget::slotLabel(s)),
                             [&](SceneDescription& d) { d.material.texture(s).path = path.toStdString(); });
        });
        connect(slotWidget, &TextureSlotWidget::textureCleared, this, [this](TextureSlot s) {
            m_document->edit(tr("Clear %1 map").arg(TextureSlotWidget::slotLabel(s)),
                             [&](SceneDescription& d) { d.material.texture(s).path.clear(); });
        });
        connect(slotWidget, &TextureSlotWidget::colorSpaceChosen, this, [this](TextureSlot s, TextureColorSpace cs) {
            m_document->edit(tr("%1 colour space").arg(TextureSlotWidget::slotLabel(s)),
                             [&](SceneDescription& d) { d.material.texture(s).colorSpace = cs; });
        });
        connect(slotWidget, &TextureSlotWidget::channelChosen, this, [this](TextureSlot s, TextureChannel c) {
            m_document->edit(tr("%1 channel").arg(TextureSlotWidget::slotLabel(s)),
                             [&](SceneDescription& d) { d.material.texture(s).channel = c; });
        });
        connect(slotWidget, &TextureSlotWidget::refused, this, &MaterialPanel::message);
    }
    layout->addWidget(maps);

    auto* factors = new QGroupBox(tr("Factors"), this);
    auto* form = new QFormLayout(factors);
    m_name = new QLineEdit(factors);
    form->addRow(tr("Name"), m_name);
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        const std::string name = m_name->text().toStdString();
        m_document->edit(tr("Rename material"), [&](SceneDescription& d) { d.material.name = name; });
    });
    for (const MaterialParameter& p : materialParameters()) {
        if (*p.label == '\0' || p.lobe != MaterialLobe::Base)
            continue; // no row in the panel (yet), or in a lobe's section
        addRow(form, p);
        if (std::string_view(p.key) == "normalStrength") {
            m_normalConvention = new QComboBox(factors);
            m_normalConvention->addItem(tr("OpenGL (+Y up)"), int(NormalConvention::OpenGL));
            m_normalConvention->addItem(tr("DirectX (flip green)"), int(NormalConvention::DirectX));
            form->addRow(tr("Normal map"), m_normalConvention);
            connect(m_normalConvention, &QComboBox::activated, this, [this](int index) {
                const auto convention = NormalConvention(m_normalConvention->itemData(index).toInt());
                m_document->edit(tr("Normal convention"),
                                 [&](SceneDescription& d) { d.material.normalConvention = convention; });
            });
        }
    }
    layout->addWidget(factors);
    m_lobes = new MaterialLobeSections(m_document, this);
    layout->addWidget(m_lobes);
    for (size_t i = 0; i < kTextureSlotCount; ++i)
        if (MaterialLobeSections::isLobeSlot(TextureSlot(i)))
            m_slots[i] = m_lobes->slotWidget(TextureSlot(i));
    connect(m_lobes, &MaterialLobeSections::message, this, &MaterialPanel::message);
    m_volumeSections = new MaterialVolumeSections(m_document, this); // opacity and volume (issue 21)
    layout->addWidget(m_volumeSections);
    m_slots[size_t(TextureSlot::Thickness)] = m_volumeSections->thicknessSlot(); // in the Volume section
    connect(m_volumeSections, &MaterialVolumeSections::message, this, &MaterialPanel::message);
    layout->addStretch(1);

    connect(m_document, &SceneDocument::changed, this, &MaterialPanel::refresh);
    refresh(kAllSceneParts);
}

void MaterialPanel::addRow(QFormLayout* form, const MaterialParameter& p)
{
    QWidget* parent = form->parentWidget();
    const QString label = tr(p.label);
    Row row;
    row.parameter = &p;
    switch (p.kind) {
    case ParameterKind::Colour:
        row.colour = new ColorButton(parent);
        row.colour->setObjectName(QString::fromLatin1(p.key));
        form->addRow(label, row.colour);
        // One colour dialog session is one undo step: the live edits merge until it closes.
        connect(row.colour, &ColorButton::colorEdited, this,
                [this, label, field = p.colour, key = std::string(p.key)](const glm::vec3& c) {
                    m_document->edit(label, [&](SceneDescription& d) { d.material.*field = c; },
                                     SceneDocument::mergeKeyFor(key.c_str()));
                });
        connect(row.colour, &ColorButton::editFinished, this, [this] { m_document->endMerge(); });
        break;
    case ParameterKind::Boolean:
        row.check = new QCheckBox(label, parent);
        row.check->setObjectName(QString::fromLatin1(p.key));
        form->addRow(QString(), row.check);
        connect(row.check, &QCheckBox::toggled, this, [this, label, field = p.boolean](bool on) {
            m_document->edit(label, [&](SceneDescription& d) { d.material.*field = on; });
        });
        break;
    case ParameterKind::Number:
        row.floats[0] = addFloat(form, label, label, QString::fromLatin1(p.key), p, 0,
                                 [field = p.number](Material& m, float v) { m.*field = v; });
        break;
    case ParameterKind::Vec2:
        for (int c = 0; c < 2; ++c)
            row.floats[size_t(c)] =
                addFloat(form, label + (c == 0 ? tr(" U") : tr(" V")), label,
                         QString::fromLatin1(p.key) + (c == 0 ? "U" : "V"), p, c,
                         [field = p.vec2, c](Material& m, float v) { (m.*field)[c] = v; });
        break;
    case ParameterKind::Integer: {
        row.integer = new QSpinBox(parent);
        row.integer->setObjectName(QString::fromLatin1(p.key));
        row.integer->setRange(int(p.uiMin), int(p.uiMax));
        row.integer->setKeyboardTracking(false);
        form->addRow(label, row.integer);
        connect(row.integer, &QSpinBox::valueChanged, this, [this, label, field = p.integer, key = std::string(p.key)](int v) {
            m_document->edit(label, [&](SceneDescription& d) { d.material.*field = v; },
                             SceneDocument::mergeKeyFor(key.c_str()));
        });
        connect(row.integer, &QSpinBox::editingFinished, this, [this] { m_document->endMerge(); });
        break;
    }
    }
    m_rows.push_back(row);
}

FloatControl* MaterialPanel::addFloat(QFormLayout* form, const QString& label, const QString& undoText,
                                      const QString& mergeKey, const MaterialParameter& p, int component,
                                      const std::function<void(Material&, float)>& set)
{
    auto* control = new FloatControl(p.uiMin, p.uiMax, p.decimals, form->parentWidget());
    control->setDefaultValue(parameterDefault(p, component));
    control->setObjectName(mergeKey);
    form->addRow(label, control);
    const std::string key = mergeKey.toStdString();
    connect(control, &FloatControl::valueEdited, this, [this, undoText, key, set](double v) {
        m_document->edit(undoText, [&](SceneDescription& d) { set(d.material, float(v)); },
                         SceneDocument::mergeKeyFor(key.c_str()));
    });
    connect(control, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
    return control;
}

const MaterialPanel::Row* MaterialPanel::rowOf(std::string_view key) const
{
    for (const Row& row : m_rows)
        if (key == row.parameter->key)
            return &row;
    return nullptr;
}

FloatControl* MaterialPanel::floatControl(std::string_view key) const
{
    const Row* row = rowOf(key);
    return row ? row->floats[0] : nullptr;
}

FloatControl* MaterialPanel::vec2Control(std::string_view key, int component) const
{
    const Row* row = rowOf(key);
    return row && row->parameter->kind == ParameterKind::Vec2 ? row->floats[size_t(component != 0)] : nullptr;
}

QSpinBox* MaterialPanel::integerControl(std::string_view key) const
{
    const Row* row = rowOf(key);
    return row ? row->integer : nullptr;
}

ColorButton* MaterialPanel::colourControl(std::string_view key) const
{
    const Row* row = rowOf(key);
    return row ? row->colour : nullptr;
}

ColorButton* MaterialPanel::baseColor() const
{
    return colourControl("baseColor");
}

void MaterialPanel::refresh(SceneParts parts)
{
    if (!(parts & ScenePart::Material))
        return;
    const Material& m = m_document->scene().material;
    for (size_t i = 0; i < kTextureSlotCount; ++i)
        m_slots[i]->showTexture(m.textures[i]);
    if (!m_name->hasFocus())
        m_name->setText(QString::fromStdString(m.name));
    for (const Row& row : m_rows) {
        const MaterialParameter& p = *row.parameter;
        if (row.colour)
            row.colour->setLinearColor(m.*p.colour);
        if (row.check) {
            const QSignalBlocker block(row.check);
            row.check->setChecked(m.*p.boolean);
        }
        if (row.integer) {
            const QSignalBlocker block(row.integer);
            row.integer->setValue(m.*p.integer);
        }
        if (p.kind == ParameterKind::Number)
            row.floats[0]->setValue(double(m.*p.number));
        if (p.kind == ParameterKind::Vec2)
            for (int c = 0; c < 2; ++c)
                row.floats[size_t(c)]->setValue(double((m.*p.vec2)[c]));
    }
    const QSignalBlocker block(m_normalConvention);
    m_normalConvention->setCurrentIndex(m_normalConvention->findData(int(m.normalConvention)));
}

} // namespace lookbench::editor
