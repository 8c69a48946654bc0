#include "editor/panels/material_panel.h"

#include "editor/document/scene_document.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace lookbench::editor {

MaterialPanel::MaterialPanel(SceneDocument* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    auto* layout = new QVBoxLayout(this);
    auto* maps = new QGroupBox(tr("Maps"), this);
    auto* mapsLayout = new QVBoxLayout(maps);
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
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
    m_baseColor = new ColorButton(factors);
    form->addRow(tr("Base colour"), m_baseColor);
    connect(m_baseColor, &ColorButton::colorEdited, this, [this](const glm::vec3& c) {
        m_document->edit(tr("Base colour"), [&](SceneDescription& d) { d.material.baseColor = c; });
    });
    m_metallic = addFloat(form, tr("Metallic"), "metallic", 0, 1, 3, &Material::metallic);
    m_roughness = addFloat(form, tr("Roughness"), "roughness", 0, 1, 3, &Material::roughness);
    m_ao = addFloat(form, tr("AO strength"), "aoStrength", 0, 1, 3, &Material::aoStrength);
    m_normalStrength = addFloat(form, tr("Normal strength"), "normalStrength", 0, 4, 3, &Material::normalStrength);
    m_normalConvention = new QComboBox(factors);
    m_normalConvention->addItem(tr("OpenGL (+Y up)"), int(NormalConvention::OpenGL));
    m_normalConvention->addItem(tr("DirectX (flip green)"), int(NormalConvention::DirectX));
    form->addRow(tr("Normal map"), m_normalConvention);
    connect(m_normalConvention, &QComboBox::activated, this, [this](int index) {
        const auto convention = NormalConvention(m_normalConvention->itemData(index).toInt());
        m_document->edit(tr("Normal convention"), [&](SceneDescription& d) { d.material.normalConvention = convention; });
    });
    m_parallax = addFloat(form, tr("Parallax scale"), "parallaxScale", 0, 0.2, 4, &Material::parallaxScale);
    m_parallaxShadows = new QCheckBox(tr("Self-shadowing"), factors);
    form->addRow(QString(), m_parallaxShadows);
    connect(m_parallaxShadows, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(tr("Parallax shadows"), [&](SceneDescription& d) { d.material.parallaxShadows = on; });
    });
    m_emissive = new ColorButton(factors);
    form->addRow(tr("Emissive colour"), m_emissive);
    connect(m_emissive, &ColorButton::colorEdited, this, [this](const glm::vec3& c) {
        m_document->edit(tr("Emissive colour"), [&](SceneDescription& d) { d.material.emissiveColor = c; });
    });
    m_emissiveStrength = addFloat(form, tr("Emissive strength"), "emissiveStrength", 0, 100, 2, &Material::emissiveStrength);
    m_ior = addFloat(form, tr("IOR"), "ior", 1, 3, 3, &Material::ior);

    // Tiling has two components on one field: edited through lambdas rather than the float table.
    auto addTiling = [&](const QString& label, const char* key, int component) {
        auto* control = new FloatControl(0.01, 64, 2, factors);
        form->addRow(label, control);
        connect(control, &FloatControl::valueEdited, this, [this, key, component](double v) {
            m_document->edit(tr("UV tiling"), [&](SceneDescription& d) { d.material.uvTiling[component] = float(v); },
                             SceneDocument::mergeKeyFor(key));
        });
        connect(control, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
        return control;
    };
    m_tilingU = addTiling(tr("Tiling U"), "tilingU", 0);
    m_tilingV = addTiling(tr("Tiling V"), "tilingV", 1);
    layout->addWidget(factors);
    layout->addStretch(1);

    connect(m_document, &SceneDocument::changed, this, &MaterialPanel::refresh);
    refresh(kAllSceneParts);
}

FloatControl* MaterialPanel::addFloat(QFormLayout* form, const QString& label, const char* key, double lo, double hi,
                                      int decimals, float Material::*field)
{
    auto* control = new FloatControl(lo, hi, decimals, form->parentWidget());
    control->setObjectName(QString::fromLatin1(key));
    form->addRow(label, control);
    connect(control, &FloatControl::valueEdited, this, [this, label, key, field](double v) {
        m_document->edit(label, [&](SceneDescription& d) { d.material.*field = float(v); },
                         SceneDocument::mergeKeyFor(key));
    });
    connect(control, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
    m_floats.emplace_back(control, field);
    return control;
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
    m_baseColor->setLinearColor(m.baseColor);
    m_emissive->setLinearColor(m.emissiveColor);
    for (auto& [control, field] : m_floats)
        control->setValue(double(m.*field));
    m_tilingU->setValue(double(m.uvTiling.x));
    m_tilingV->setValue(double(m.uvTiling.y));
    {
        const QSignalBlocker block(m_normalConvention);
        m_normalConvention->setCurrentIndex(m_normalConvention->findData(int(m.normalConvention)));
    }
    const QSignalBlocker block(m_parallaxShadows);
    m_parallaxShadows->setChecked(m.parallaxShadows);
}

} // namespace lookbench::editor
