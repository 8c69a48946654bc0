#include "editor/panels/material_lobe_sections.h"

#include "editor/document/scene_document.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"
#include "material/material_lobes.h"

#include <QFormLayout>
#include <QToolButton>
#include <QVBoxLayout>

#include <string>
#include <string_view>

namespace lookbench::editor {
namespace {

bool lobeOn(MaterialLobe lobe, const Material& m)
{
    switch (lobe) {
    case MaterialLobe::Clearcoat: return clearcoatOn(m);
    case MaterialLobe::Sheen: return sheenOn(m);
    case MaterialLobe::Specular: return specularOn(m);
    case MaterialLobe::Anisotropy: return anisotropyOn(m);
    case MaterialLobe::Iridescence: return iridescenceOn(m);
    case MaterialLobe::Base:
    case MaterialLobe::Opacity: // their own sections: material_volume_sections.h
    case MaterialLobe::Volume: break;
    }
    return true;
}

// The factor texture beside a lobe parameter (glTF's <key>Texture), or Count for none.
TextureSlot factorSlotOf(std::string_view key)
{
    constexpr std::pair<const char*, TextureSlot> kFactorSlots[] = {
        {"clearcoat", TextureSlot::Clearcoat},         {"clearcoatRoughness", TextureSlot::ClearcoatRoughness},
        {"sheenColor", TextureSlot::SheenColor},       {"sheenRoughness", TextureSlot::SheenRoughness},
        {"specular", TextureSlot::Specular},           {"specularColor", TextureSlot::SpecularColor},
        {"iridescence", TextureSlot::Iridescence},     {"iridescenceThickness", TextureSlot::IridescenceThickness}};
    for (const auto& [name, slot] : kFactorSlots)
        if (key == name)
            return slot;
    return TextureSlot::Count;
}

// Angles are stored in radians (glTF's anisotropyRotation) and shown in degrees.
double displayScaleOf(std::string_view key)
{
    return key == "anisotropyRotation" ? 180.0 / 3.14159265358979323846 : 1.0;
}

} // namespace

bool MaterialLobeSections::isLobeSlot(TextureSlot slot)
{
    return slot == TextureSlot::ClearcoatNormal || slot == TextureSlot::Clearcoat ||
           slot == TextureSlot::ClearcoatRoughness || slot == TextureSlot::SheenColor ||
           slot == TextureSlot::SheenRoughness || slot == TextureSlot::Specular || slot == TextureSlot::SpecularColor ||
           slot == TextureSlot::Anisotropy || slot == TextureSlot::Iridescence ||
           slot == TextureSlot::IridescenceThickness;
}

MaterialLobeSections::MaterialLobeSections(SceneDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    addSection(MaterialLobe::Clearcoat, tr("Clear coat"), TextureSlot::ClearcoatNormal, true);
    addSection(MaterialLobe::Sheen, tr("Sheen"), TextureSlot::Count, false);
    addSection(MaterialLobe::Specular, tr("Specular (dielectric)"), TextureSlot::Count, false);
    addSection(MaterialLobe::Anisotropy, tr("Anisotropy"), TextureSlot::Anisotropy, true);
    addSection(MaterialLobe::Iridescence, tr("Iridescence"), TextureSlot::Count, false);
    connect(m_document, &SceneDocument::changed, this, &MaterialLobeSections::refresh);
    const Material& m = m_document->scene().material;
    for (Section& s : m_sections) {
        s.wasOn = lobeOn(s.lobe, m);
        s.header->setChecked(s.wasOn);
    }
    refresh(kAllSceneParts);
}

void MaterialLobeSections::addSection(MaterialLobe lobe, const QString& title, TextureSlot slot, bool hasSlot)
{
    Section section{lobe};
    section.header = new QToolButton(this);
    section.header->setText(title);
    section.header->setObjectName(title);
    section.header->setCheckable(true);
    section.header->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    section.header->setAutoRaise(true);
    section.header->setArrowType(Qt::RightArrow);
    section.body = new QWidget(this);
    section.body->setVisible(false);
    QToolButton* header = section.header;
    QWidget* body = section.body;
    connect(header, &QToolButton::toggled, this, [header, body](bool open) {
        header->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
        body->setVisible(open);
    });
    auto* form = new QFormLayout(section.body);
    for (const MaterialParameter& p : materialParameters()) {
        if (p.lobe != lobe || *p.label == '\0')
            continue;
        Row row{&p};
        row.displayScale = displayScaleOf(p.key);
        const QString label = row.displayScale != 1.0 ? tr("%1 (degrees)").arg(tr(p.label)) : tr(p.label);
        if (p.kind == ParameterKind::Colour) {
            row.colour = new ColorButton(section.body);
            row.colour->setObjectName(QString::fromLatin1(p.key));
            form->addRow(label, row.colour);
            // The colour editor previews live: its whole session is one undo step, as in the base's rows.
            const char* key = p.key;
            connect(row.colour, &ColorButton::colorEdited, this, [this, label, key, field = p.colour](const glm::vec3& c) {
                m_document->edit(label, [&](SceneDescription& d) { d.material.*field = c; },
                                 SceneDocument::mergeKeyFor(key));
            });
            connect(row.colour, &ColorButton::editFinished, this, [this] { m_document->endMerge(); });
        } else if (p.kind == ParameterKind::Number) {
            const double scale = row.displayScale;
            row.number = new FloatControl(p.uiMin * scale, p.uiMax * scale, scale != 1.0 ? 1 : p.decimals, section.body);
            row.number->setObjectName(QString::fromLatin1(p.key));
            form->addRow(label, row.number);
            const char* key = p.key;
            connect(row.number, &FloatControl::valueEdited, this, [this, label, key, scale, field = p.number](double v) {
                m_document->edit(label, [&](SceneDescription& d) { d.material.*field = float(v / scale); },
                                 SceneDocument::mergeKeyFor(key));
            });
            connect(row.number, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
        } else if (p.kind == ParameterKind::Vec2) {
            addRangeRows(form, p); // a lobe's vec2 is a range: iridescenceThickness's [minimum, maximum]
            if (const TextureSlot slot = factorSlotOf(p.key); slot != TextureSlot::Count)
                addSlot(form, slot);
            continue;
        } else {
            continue;
        }
        m_rows.push_back(row);
        // The factor's texture right under it, as base colour has its map (glTF multiplies the two).
        if (const TextureSlot slot = factorSlotOf(p.key); slot != TextureSlot::Count)
            addSlot(form, slot);
    }
    if (hasSlot)
        addSlot(form, slot);
    auto* outer = static_cast<QVBoxLayout*>(layout());
    outer->addWidget(section.header);
    outer->addWidget(section.body);
    m_sections.push_back(section);
}

void MaterialLobeSections::addRangeRows(QFormLayout* form, const MaterialParameter& p)
{
    static constexpr const char* kEnds[2][2] = {{"%1 min (nm)", ".0"}, {"%1 max (nm)", ".1"}};
    for (int component = 0; component < 2; ++component) {
        Row row{&p};
        row.component = component;
        const QString label = tr(kEnds[component][0]).arg(tr(p.label));
        row.number = new FloatControl(p.uiMin, p.uiMax, p.decimals, form->parentWidget());
        row.number->setObjectName(QString::fromLatin1(p.key) + QString::fromLatin1(kEnds[component][1]));
        form->addRow(label, row.number);
        const int mergeKey = SceneDocument::mergeKeyFor((std::string(p.key) + kEnds[component][1]).c_str());
        connect(row.number, &FloatControl::valueEdited, this,
                [this, label, mergeKey, component, field = p.vec2](double v) {
                    m_document->edit(label, [&](SceneDescription& d) { (d.material.*field)[component] = float(v); },
                                     mergeKey);
                });
        connect(row.number, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
        m_rows.push_back(row);
    }
}

void MaterialLobeSections::addSlot(QFormLayout* form, TextureSlot slot)
{
    auto* slotWidget = new TextureSlotWidget(slot, form->parentWidget());
    form->addRow(slotWidget);
    m_slots.push_back(slotWidget);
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
    connect(slotWidget, &TextureSlotWidget::refused, this, &MaterialLobeSections::message);
}

void MaterialLobeSections::refresh(SceneParts parts)
{
    if (!(parts & ScenePart::Material))
        return;
    const Material& m = m_document->scene().material;
    for (Section& s : m_sections) {
        // Opened when the lobe comes on, closed when it goes off; otherwise the artist's choice stays.
        const bool on = lobeOn(s.lobe, m);
        if (on != s.wasOn)
            s.header->setChecked(on);
        s.wasOn = on;
    }
    for (const Row& row : m_rows) {
        if (row.number && row.component >= 0)
            row.number->setValue(double((m.*row.parameter->vec2)[row.component]));
        else if (row.number)
            row.number->setValue(double(m.*row.parameter->number) * row.displayScale);
        if (row.colour)
            row.colour->setLinearColor(m.*row.parameter->colour);
    }
    for (TextureSlotWidget* slot : m_slots)
        slot->showTexture(m.texture(slot->slot()));
}

TextureSlotWidget* MaterialLobeSections::slotWidget(TextureSlot slot) const
{
    for (TextureSlotWidget* w : m_slots)
        if (w->slot() == slot)
            return w;
    return nullptr;
}

QToolButton* MaterialLobeSections::header(MaterialLobe lobe) const
{
    for (const Section& s : m_sections)
        if (s.lobe == lobe)
            return s.header;
    return nullptr;
}

FloatControl* MaterialLobeSections::floatControl(const char* key, int component) const
{
    for (const Row& row : m_rows)
        if (row.number && std::string_view(key) == row.parameter->key && row.component == component)
            return row.number;
    return nullptr;
}

ColorButton* MaterialLobeSections::colourButton(const char* key) const
{
    for (const Row& row : m_rows)
        if (row.colour && std::string_view(key) == row.parameter->key)
            return row.colour;
    return nullptr;
}

} // namespace lookbench::editor
