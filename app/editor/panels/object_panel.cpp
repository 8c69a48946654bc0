#include "editor/panels/object_panel.h"

#include "editor/document/scene_document.h"
#include "editor/widgets/vec3_control.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>

namespace lookbench::editor {
namespace {
Transform& transformOf(SceneObjects& o, SceneObject which)
{
    switch (which) {
    case SceneObject::Sphere: return o.sphereTransform;
    case SceneObject::Plane: return o.planeTransform;
    case SceneObject::Model: break;
    }
    return o.modelTransform;
}
} // namespace

ObjectPanel::ObjectPanel(SceneDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_sphere(new QCheckBox(tr("Sphere"), this)),
      m_plane(new QCheckBox(tr("Ground plane"), this)), m_shadowCatcher(new QCheckBox(tr("Shadow catcher"), this)),
      m_model(new QCheckBox(tr("Model"), this)),
      m_applyMaterial(new QCheckBox(tr("Use the edited material on the model"), this)), m_modelName(new QLabel(this)),
      m_selected(new QComboBox(this)), m_position(new Vec3Control(-1000, 1000, 0.1, this)),
      m_rotation(new Vec3Control(-360, 360, 5, this)), m_scale(new Vec3Control(0.001, 1000, 0.1, this)),
      m_progress(new QProgressBar(this)), m_cancel(new QPushButton(tr("Cancel"), this))
{
    auto* form = new QFormLayout(this);
    auto* shown = new QHBoxLayout;
    shown->addWidget(m_sphere);
    shown->addWidget(m_plane);
    shown->addWidget(m_model);
    form->addRow(tr("Show"), shown);
    form->addRow(QString(), m_shadowCatcher); // under the plane it belongs to; one row keeps the dock narrow
    auto* open = new QPushButton(tr("Open model..."), this);
    form->addRow(open, m_modelName);
    auto* progress = new QHBoxLayout;
    progress->addWidget(m_progress, 1);
    progress->addWidget(m_cancel);
    form->addRow(progress);
    m_progress->setRange(0, 100);
    m_progress->hide();
    m_cancel->hide();
    form->addRow(QString(), m_applyMaterial);
    m_selected->addItem(tr("Sphere"), int(SceneObject::Sphere));
    m_selected->addItem(tr("Ground plane"), int(SceneObject::Plane));
    m_selected->addItem(tr("Model"), int(SceneObject::Model));
    form->addRow(tr("Transform of"), m_selected);
    form->addRow(tr("Position"), m_position);
    form->addRow(tr("Rotation (deg)"), m_rotation);
    form->addRow(tr("Scale"), m_scale);

    connect(m_sphere, &QCheckBox::toggled, this, [this](bool on) {
        setShown(SceneObject::Sphere, on);
        emit shownToggled(SceneObject::Sphere, on);
    });
    connect(m_plane, &QCheckBox::toggled, this, [this](bool on) { setShown(SceneObject::Plane, on); });
    m_shadowCatcher->setToolTip(tr("The ground shows only the shadows over the background (and in transparent "
                                   "exports only their alpha)"));
    connect(m_shadowCatcher, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(on ? tr("Shadow catcher on") : tr("Shadow catcher off"),
                         [&](SceneDescription& d) { d.objects.shadowCatcher = on; });
    });
    connect(m_model, &QCheckBox::toggled, this, [this](bool on) { setShown(SceneObject::Model, on); });
    connect(m_applyMaterial, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(tr("Material on model"), [&](SceneDescription& d) { d.objects.applyMaterialToModel = on; });
    });
    connect(open, &QPushButton::clicked, this, &ObjectPanel::openModelRequested);
    connect(m_cancel, &QPushButton::clicked, this, &ObjectPanel::cancelModelRequested);
    connect(m_selected, &QComboBox::currentIndexChanged, this, [this] { refresh(ScenePart::Objects); });
    connect(m_position, &Vec3Control::valueEdited, this,
            [this](const glm::vec3& v) { editTransform(tr("Move object"), "objectPosition", 0, v); });
    connect(m_rotation, &Vec3Control::valueEdited, this,
            [this](const glm::vec3& v) { editTransform(tr("Rotate object"), "objectRotation", 1, v); });
    connect(m_scale, &Vec3Control::valueEdited, this,
            [this](const glm::vec3& v) { editTransform(tr("Scale object"), "objectScale", 2, v); });
    for (Vec3Control* c : {m_position, m_rotation, m_scale})
        connect(c, &Vec3Control::editFinished, this, [this] { m_document->endMerge(); });
    connect(m_document, &SceneDocument::changed, this, &ObjectPanel::refresh);
    refresh(kAllSceneParts);
}

void ObjectPanel::setShown(SceneObject object, bool shown)
{
    const QString what = object == SceneObject::Sphere ? tr("sphere") : object == SceneObject::Plane ? tr("plane") : tr("model");
    m_document->edit((shown ? tr("Show %1") : tr("Hide %1")).arg(what), [&](SceneDescription& d) {
        switch (object) {
        case SceneObject::Sphere: d.objects.showSphere = shown; break;
        case SceneObject::Plane: d.objects.showPlane = shown; break;
        case SceneObject::Model: d.objects.showModel = shown; break;
        }
    });
}

void ObjectPanel::selectObject(SceneObject object)
{
    m_selected->setCurrentIndex(m_selected->findData(int(object)));
}

SceneObject ObjectPanel::selectedObject() const
{
    return SceneObject(m_selected->currentData().toInt());
}

QCheckBox* ObjectPanel::shownBox(SceneObject object) const
{
    return object == SceneObject::Sphere ? m_sphere : object == SceneObject::Plane ? m_plane : m_model;
}

void ObjectPanel::showModelProgress(const QString& text, int percent)
{
    m_progress->setVisible(percent >= 0);
    m_cancel->setVisible(percent >= 0);
    if (percent >= 0)
        m_progress->setValue(percent);
    m_modelName->setText(text);
}

void ObjectPanel::editTransform(const QString& text, const char* key, int component, const glm::vec3& value)
{
    const SceneObject which = selectedObject();
    m_document->edit(text, [&](SceneDescription& d) {
        Transform& t = transformOf(d.objects, which);
        (component == 0 ? t.position : component == 1 ? t.rotationDegrees : t.scale) = value;
    }, SceneDocument::mergeKeyFor(key) + int(which)); // one merge key per object and component
}

void ObjectPanel::refresh(SceneParts parts)
{
    if (!(parts & ScenePart::Objects))
        return;
    SceneObjects objects = m_document->scene().objects;
    for (auto [box, on] : {std::pair{m_sphere, objects.showSphere}, std::pair{m_plane, objects.showPlane},
                           std::pair{m_shadowCatcher, objects.shadowCatcher},
                           std::pair{m_model, objects.showModel}, std::pair{m_applyMaterial, objects.applyMaterialToModel}}) {
        const QSignalBlocker block(box);
        box->setChecked(on);
    }
    m_shadowCatcher->setEnabled(objects.showPlane); // it is the plane's
    const bool hasModel = !objects.modelPath.empty();
    m_model->setEnabled(hasModel);
    m_applyMaterial->setEnabled(hasModel);
    if (!m_progress->isVisible())
        m_modelName->setText(hasModel ? QFileInfo(QString::fromStdString(objects.modelPath)).fileName() : tr("(no model)"));
    const Transform& t = transformOf(objects, selectedObject());
    m_position->setValue(t.position);
    m_rotation->setValue(t.rotationDegrees);
    m_scale->setValue(t.scale);
}

} // namespace lookbench::editor
