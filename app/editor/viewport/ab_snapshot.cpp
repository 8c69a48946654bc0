#include "editor/viewport/ab_snapshot.h"

#include "editor/document/scene_document.h"
#include "editor/panels/environment_panel.h"
#include "ibl/environment_maps.h"

#include <QAction>
#include <QFileInfo>

namespace lookbench::editor {
namespace {
QString label(const QString& side, const Material& material, const EnvironmentSettings& environment)
{
    const QString hdri = environment.hdriPath.empty() ? defaultHdriPath() : QString::fromStdString(environment.hdriPath);
    return QStringLiteral("%1  %2  \u00b7  %3")
        .arg(side, QString::fromStdString(material.name), QFileInfo(hdri).completeBaseName());
}
} // namespace

AbSnapshot::AbSnapshot(SceneDocument* document, std::function<std::shared_ptr<EnvironmentMaps>()> onScreen,
                       QObject* parent)
    : QObject(parent), m_document(document), m_onScreen(std::move(onScreen)),
      m_snapshotAction(new QAction(tr("Snapshot &A"), this)), m_swapAction(new QAction(tr("S&wap A and B"), this)),
      m_clearAction(new QAction(tr("&Clear A"), this))
{
    m_snapshotAction->setObjectName("snapshotA");
    m_snapshotAction->setToolTip(tr("Keep the current material and environment as A (left of the divider); "
                                    "go on editing B (right)"));
    m_swapAction->setObjectName("swapAB");
    m_swapAction->setToolTip(tr("A and B change places: the document takes A's material and environment"));
    m_clearAction->setObjectName("clearA");
    m_clearAction->setToolTip(tr("End the A/B comparison"));
    connect(m_snapshotAction, &QAction::triggered, this, &AbSnapshot::take);
    connect(m_swapAction, &QAction::triggered, this, &AbSnapshot::swap);
    connect(m_clearAction, &QAction::triggered, this, &AbSnapshot::clear);
    refreshActions();
}

SceneDescription AbSnapshot::sceneA(const SceneDescription& b) const
{
    SceneDescription a = b;
    if (m_material) {
        a.material = *m_material;
        a.environment = m_environment;
    }
    return a;
}

void AbSnapshot::take()
{
    m_material = m_document->scene().material;
    m_environment = m_document->scene().environment;
    m_maps = m_onScreen ? m_onScreen() : nullptr;
    refreshActions();
    emit changed();
}

void AbSnapshot::swap()
{
    if (!m_material)
        return;
    const Material material = *m_material;
    const EnvironmentSettings environment = m_environment;
    take(); // B, as it is now, becomes A
    // The document becomes the old A; a different HDRI is baked for B as any HDRI change is.
    m_document->edit(tr("Swap A and B"), [&](SceneDescription& d) {
        d.material = material;
        d.environment = environment;
    });
}

void AbSnapshot::offer(const std::shared_ptr<EnvironmentMaps>& onScreen)
{
    if (!m_material || !onScreen || onScreen == m_maps)
        return;
    const QString hdri = m_environment.hdriPath.empty() ? defaultHdriPath() : QString::fromStdString(m_environment.hdriPath);
    const std::string wanted = QFileInfo(hdri).fileName().toStdString(); // maps are named by file name
    if (onScreen->sourceName != wanted)
        return;
    if (m_maps && m_maps->sourceName == wanted && m_maps->environmentSize >= onScreen->environmentSize)
        return;
    m_maps = onScreen;
    emit changed();
}

void AbSnapshot::clear()
{
    m_material.reset();
    m_maps.reset(); // the viewport's baker may reuse the maps once nothing holds them
    refreshActions();
    emit changed();
}

QString AbSnapshot::labelA() const
{
    return m_material ? label(QStringLiteral("A"), *m_material, m_environment) : QString();
}

QString AbSnapshot::labelB() const
{
    const SceneDescription& b = m_document->scene();
    return label(QStringLiteral("B"), b.material, b.environment);
}

void AbSnapshot::refreshActions()
{
    m_swapAction->setEnabled(active());
    m_clearAction->setEnabled(active());
}

} // namespace lookbench::editor
