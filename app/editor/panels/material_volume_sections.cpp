#include "editor/panels/material_volume_sections.h"

#include "editor/document/scene_document.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"
#include "material/material_lobes.h"
#include "material/material_parameters.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace lookbench::editor {
namespace {
// What unticking "No absorption" starts from: one mesh unit.
constexpr float kFirstAttenuationDistance = 1.0f;
} // namespace

MaterialVolumeSections::MaterialVolumeSections(SceneDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    m_opacity = addSection(tr("Opacity"));
    auto* opacityForm = static_cast<QFormLayout*>(m_opacity.body->layout());
    m_alphaMode = new QComboBox(m_opacity.body);
    m_alphaMode->setObjectName("alphaMode");
    m_alphaMode->addItem(tr("Opaque"), int(AlphaMode::Opaque));
    m_alphaMode->addItem(tr("Mask (cutoff)"), int(AlphaMode::Mask));
    m_alphaMode->addItem(tr("Blend"), int(AlphaMode::Blend));
    opacityForm->addRow(tr("Alpha mode"), m_alphaMode);
    connect(m_alphaMode, &QComboBox::activated, this, [this](int index) {
        const auto mode = AlphaMode(m_alphaMode->itemData(index).toInt());
        m_document->edit(tr("Alpha mode"), [&](SceneDescription& d) { d.material.alphaMode = mode; });
    });
    m_opacityValue = addNumber(m_opacity.body, "opacity");
    m_cutoff = addNumber(m_opacity.body, "alphaCutoff");
    m_cutoffLabel = qobject_cast<QLabel*>(opacityForm->labelForField(m_cutoff));

    m_volume = addSection(tr("Volume"));
    auto* volumeForm = static_cast<QFormLayout*>(m_volume.body->layout());
    m_thickness = addNumber(m_volume.body, "thickness");
    m_thicknessSlot = addSlot(m_volume.body, TextureSlot::Thickness); // G times the thickness
    m_attenuationColor = new ColorButton(m_volume.body);
    m_attenuationColor->setObjectName("attenuationColor");
    volumeForm->addRow(tr("Attenuation colour"), m_attenuationColor);
    // One colour dialog session is one undo step: the live edits merge until it closes.
    connect(m_attenuationColor, &ColorButton::colorEdited, this, [this](const glm::vec3& c) {
        m_document->edit(
            tr("Attenuation colour"), [&](SceneDescription& d) { d.material.attenuationColor = c; },
            SceneDocument::mergeKeyFor("attenuationColor"));
    });
    connect(m_attenuationColor, &ColorButton::editFinished, this, [this] { m_document->endMerge(); });
    m_noAbsorption = new QCheckBox(tr("No absorption (infinite distance)"), m_volume.body);
    m_noAbsorption->setObjectName("noAbsorption");
    volumeForm->addRow(QString(), m_noAbsorption);
    connect(m_noAbsorption, &QCheckBox::toggled, this, [this](bool infinite) {
        const float distance = infinite ? std::numeric_limits<float>::infinity() : kFirstAttenuationDistance;
        m_document->edit(tr("Attenuation distance"),
                         [&](SceneDescription& d) { d.material.attenuationDistance = distance; });
    });
    m_distance = addNumber(m_volume.body, "attenuationDistance");

    connect(m_document, &SceneDocument::changed, this, &MaterialVolumeSections::refresh);
    const Material& m = m_document->scene().material;
    m_opacity.wasOn = alphaOn(m);
    m_opacity.header->setChecked(m_opacity.wasOn);
    m_volume.wasOn = volumeOn(m);
    m_volume.header->setChecked(m_volume.wasOn);
    refresh(kAllSceneParts);
}

MaterialVolumeSections::Section MaterialVolumeSections::addSection(const QString& title)
{
    Section section;
    section.header = new QToolButton(this);
    section.header->setText(title);
    section.header->setObjectName(title);
    section.header->setCheckable(true);
    section.header->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    section.header->setAutoRaise(true);
    section.header->setArrowType(Qt::RightArrow);
    section.body = new QWidget(this);
    section.body->setVisible(false);
    new QFormLayout(section.body);
    QToolButton* header = section.header;
    QWidget* body = section.body;
    connect(header, &QToolButton::toggled, this, [header, body](bool open) {
        header->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
        body->setVisible(open);
    });
    layout()->addWidget(section.header);
    layout()->addWidget(section.body);
    return section;
}

// A row of the parameter table (its label, slider range, precision and default), one undo step per drag.
FloatControl* MaterialVolumeSections::addNumber(QWidget* body, const char* key)
{
    const MaterialParameter* p = findMaterialParameter(key);
    auto* control = new FloatControl(p->uiMin, p->uiMax, p->decimals, body);
    if (std::isfinite(parameterDefault(*p)))
        control->setDefaultValue(parameterDefault(*p));
    control->setObjectName(QString::fromLatin1(key));
    const QString label = tr(p->label);
    static_cast<QFormLayout*>(body->layout())->addRow(label, control);
    connect(control, &FloatControl::valueEdited, this, [this, label, key, field = p->number](double v) {
        m_document->edit(
            label, [&](SceneDescription& d) { d.material.*field = float(v); }, SceneDocument::mergeKeyFor(key));
    });
    connect(control, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
    return control;
}

// A texture slot in a section's form; loading, clearing and the colour space are undoable edits.
TextureSlotWidget* MaterialVolumeSections::addSlot(QWidget* body, TextureSlot slot)
{
    auto* widget = new TextureSlotWidget(slot, body);
    static_cast<QFormLayout*>(body->layout())->addRow(widget);
    connect(widget, &TextureSlotWidget::textureChosen, this, [this](TextureSlot s, const QString& path) {
        m_document->edit(tr("Load %1 map").arg(TextureSlotWidget::slotLabel(s)),
                         [&](SceneDescription& d) { d.material.texture(s).path = path.toStdString(); });
    });
    connect(widget, &TextureSlotWidget::textureCleared, this, [this](TextureSlot s) {
        m_document->edit(tr("Clear %1 map").arg(TextureSlotWidget::slotLabel(s)),
                         [&](SceneDescription& d) { d.material.texture(s).path.clear(); });
    });
    connect(widget, &TextureSlotWidget::colorSpaceChosen, this, [this](TextureSlot s, TextureColorSpace cs) {
        m_document->edit(tr("%1 colour space").arg(TextureSlotWidget::slotLabel(s)),
                         [&](SceneDescription& d) { d.material.texture(s).colorSpace = cs; });
    });
    connect(widget, &TextureSlotWidget::refused, this, &MaterialVolumeSections::message);
    return widget;
}

void MaterialVolumeSections::refresh(SceneParts parts)
{
    if (!(parts & ScenePart::Material))
        return;
    const Material& m = m_document->scene().material;
    // Opened when the part comes on, closed when it goes off; otherwise the artist's choice stays.
    for (auto [section, on] : {std::pair{&m_opacity, alphaOn(m)}, std::pair{&m_volume, volumeOn(m)}}) {
        if (on != section->wasOn)
            section->header->setChecked(on);
        section->wasOn = on;
    }
    {
        const QSignalBlocker block(m_alphaMode);
        m_alphaMode->setCurrentIndex(m_alphaMode->findData(int(m.alphaMode)));
    }
    m_opacityValue->setValue(double(m.opacity));
    m_cutoff->setValue(double(m.alphaCutoff));
    // The cutoff means something in mask mode only.
    m_cutoff->setVisible(m.alphaMode == AlphaMode::Mask);
    if (m_cutoffLabel)
        m_cutoffLabel->setVisible(m.alphaMode == AlphaMode::Mask);
    m_thickness->setValue(double(m.thickness));
    m_thicknessSlot->showTexture(m.texture(TextureSlot::Thickness));
    m_attenuationColor->setLinearColor(m.attenuationColor);
    const bool infinite = !std::isfinite(m.attenuationDistance);
    {
        const QSignalBlocker block(m_noAbsorption);
        m_noAbsorption->setChecked(infinite);
    }
    m_distance->setEnabled(!infinite);
    if (!infinite)
        m_distance->setValue(double(m.attenuationDistance));
}

} // namespace lookbench::editor
