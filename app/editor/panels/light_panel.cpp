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
      m_intensity(new FloatControl(0, 500, 2, this)), m_position(new Vec3Control(-100, 100, 0.1, this))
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
    connect(m_document, &SceneDocument::changed, this, &LightPanel::refresh);
    refresh(kAllSceneParts);
}

void LightPanel::refresh(SceneParts parts)
{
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
}

} // namespace lookbench::editor
