#include "editor/panels/light_panel.h"

#include "editor/document/scene_document.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"
#include "editor/widgets/vec3_control.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QSignalBlocker>

namespace lookbench::editor {

LightPanel::LightPanel(SceneDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_enabled(new QCheckBox(tr("On"), this)), m_color(new ColorButton(this)),
      m_intensity(new FloatControl(0, 500, 2, this)), m_position(new Vec3Control(-100, 100, 0.1, this)),
      m_shadows(new QCheckBox(tr("Cast shadows"), this)), m_size(new FloatControl(0, 2, 3, this)),
      m_contact(new QCheckBox(tr("Sphere occludes the sky"), this))
{
    auto* form = new QFormLayout(this);
    form->addRow(tr("Point light"), m_enabled);
    form->addRow(tr("Colour"), m_color);
    form->addRow(tr("Intensity"), m_intensity);
    form->addRow(tr("Position"), m_position);

    connect(m_enabled, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(on ? tr("Light on") : tr("Light off"), [&](SceneDescription& d) { d.light.enabled = on; });
    });
    connect(m_color, &ColorButton::colorEdited, this, [this](const glm::vec3& c) {
        m_document->edit(tr("Light colour"), [&](SceneDescription& d) { d.light.color = c; },
                         SceneDocument::mergeKeyFor("lightColour"));
    });
    connect(m_color, &ColorButton::editFinished, this, [this] { m_document->endMerge(); });
    m_intensity->setDefaultValue(double(PointLight{}.intensity));
    connect(m_intensity, &FloatControl::valueEdited, this, [this](double v) {
        m_document->edit(tr("Light intensity"), [&](SceneDescription& d) { d.light.intensity = float(v); },
                         SceneDocument::mergeKeyFor("lightIntensity"));
    });
    connect(m_position, &Vec3Control::valueEdited, this, [this](const glm::vec3& p) {
        m_document->edit(tr("Move light"), [&](SceneDescription& d) { d.light.position = p; },
                         SceneDocument::mergeKeyFor("lightPosition"));
    });
    connect(m_intensity, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
    connect(m_position, &Vec3Control::editFinished, this, [this] { m_document->endMerge(); });
    addShadowControls(form);
    connect(m_document, &SceneDocument::changed, this, &LightPanel::refresh);
    refresh(kAllSceneParts);
}

void LightPanel::addShadowControls(QFormLayout* form)
{
    form->addRow(tr("Shadows"), m_shadows);
    form->addRow(tr("Size"), m_size);
    m_size->setToolTip(tr("Radius of the light: wider soft shadow edges, growing with the distance from the caster"));
    connect(m_shadows, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(on ? tr("Light shadows on") : tr("Light shadows off"),
                         [&](SceneDescription& d) { d.light.castsShadows = on; });
    });
    connect(m_size, &FloatControl::valueEdited, this, [this](double v) {
        m_document->edit(tr("Light size"), [&](SceneDescription& d) { d.light.size = float(v); },
                         SceneDocument::mergeKeyFor("lightSize"));
    });
    connect(m_size, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
    form->addRow(tr("Contact"), m_contact);
    m_contact->setToolTip(tr("The preview sphere darkens the environment lighting of the ground around it"));
    connect(m_contact, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(on ? tr("Contact occlusion on") : tr("Contact occlusion off"),
                         [&](SceneDescription& d) { d.options.contactOcclusion = on; });
    });
}

void LightPanel::refresh(SceneParts parts)
{
    if (parts & ScenePart::Options) {
        const QSignalBlocker block(m_contact);
        m_contact->setChecked(m_document->scene().options.contactOcclusion);
    }
    if (!(parts & ScenePart::Light))
        return;
    const PointLight& l = m_document->scene().light;
    {
        const QSignalBlocker block(m_enabled);
        m_enabled->setChecked(l.enabled);
    }
    m_color->setLinearColor(l.color);
    m_intensity->setValue(double(l.intensity));
    m_position->setValue(l.position);
    {
        const QSignalBlocker block(m_shadows);
        m_shadows->setChecked(l.castsShadows);
    }
    m_size->setValue(double(l.size));
}

} // namespace lookbench::editor
