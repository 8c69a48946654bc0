#include "editor/panels/ocio_config_chooser.h"

#include "display/ocio_config.h"
#include "editor/document/scene_document.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QUndoStack>

#include <algorithm>

namespace lookbench::editor {

OcioConfigChooser::OcioConfigChooser(SceneDocument* document, std::shared_ptr<const OcioConfig> startup,
                                     QWidget* parent)
    : QWidget(parent), m_document(document), m_startup(std::move(startup)), m_current(m_startup),
      m_source(new QLabel(this)), m_error(new QLabel(this)), m_choose(new QPushButton(tr("Choose..."), this)),
      m_reset(new QPushButton(tr("Use $OCIO / built-in"), this))
{
    m_source->setObjectName("ocioConfigSource");
    m_source->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setObjectName("ocioConfigError");
    m_error->setWordWrap(true);
    m_error->setStyleSheet("color: #d04040;");
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->hide();
    m_choose->setObjectName("chooseOcioConfig");
    m_reset->setObjectName("defaultOcioConfig");
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(m_source, 0, 0, 1, 2);
    grid->addWidget(m_choose, 1, 0);
    grid->addWidget(m_reset, 1, 1);
    grid->addWidget(m_error, 2, 0, 1, 2);

    connect(m_choose, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Choose an OCIO config"), {},
                                                          tr("OCIO config (*.ocio);;All files (*)"));
        if (!path.isEmpty())
            chooseFile(path);
    });
    connect(m_reset, &QPushButton::clicked, this, &OcioConfigChooser::useDefault);
    connect(m_document, &SceneDocument::ocioConfigPathChanged, this, &OcioConfigChooser::onPathChanged);
    if (!m_document->ocioConfigPath().isEmpty())
        onPathChanged(m_document->ocioConfigPath());
    refreshLabel();
}

QString OcioConfigChooser::errorText() const
{
    return m_error->isHidden() ? QString() : m_error->text();
}

void OcioConfigChooser::showError(const QString& text)
{
    m_error->setText(text);
    m_error->setVisible(!text.isEmpty());
}

bool OcioConfigChooser::chooseFile(const QString& path)
{
    std::string error;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    std::shared_ptr<const OcioConfig> config = OcioConfig::loadFile(absolute.toStdString(), &error);
    if (!config) {
        showError(tr("%1\nStill using %2.").arg(QString::fromStdString(error), m_source->text()));
        return false;
    }
    m_loaded = config;
    record(absolute, *config);
    return true;
}

void OcioConfigChooser::useDefault()
{
    if (m_startup)
        record({}, *m_startup);
    else
        m_document->setOcioConfigPath({});
}

void OcioConfigChooser::record(const QString& path, const OcioConfig& config)
{
    const DisplaySettings& d = m_document->scene().display;
    const auto displays = config.displays();
    const auto views = config.views(d.ocioDisplay);
    const auto looks = config.looks();
    const bool displayOk = std::find(displays.begin(), displays.end(), d.ocioDisplay) != displays.end() &&
                           std::find(views.begin(), views.end(), d.ocioView) != views.end();
    const bool lookOk = d.ocioLook.empty() || std::find(looks.begin(), looks.end(), d.ocioLook) != looks.end();
    if (path == m_document->ocioConfigPath() && displayOk && lookOk)
        return; // nothing to record
    QUndoStack* undo = m_document->undoStack();
    undo->beginMacro(tr("OCIO config (look)"));
    m_document->setOcioConfigPath(path);
    if (!displayOk || !lookOk)
        m_document->edit(tr("OCIO display"), [&](SceneDescription& s) {
            if (!displayOk) {
                s.display.ocioDisplay = config.defaultDisplay();
                s.display.ocioView = config.defaultView(s.display.ocioDisplay);
            }
            if (!lookOk)
                s.display.ocioLook.clear();
        });
    undo->endMacro();
}

void OcioConfigChooser::onPathChanged(const QString& path)
{
    std::shared_ptr<const OcioConfig> next = m_startup;
    if (!path.isEmpty()) {
        std::string error;
        next = m_loaded && QString::fromStdString(m_loaded->source()) == path
                   ? m_loaded
                   : OcioConfig::loadFile(path.toStdString(), &error);
        if (!next) { // e.g. a look naming a config that is gone: the display keeps the config it has
            showError(tr("%1\nStill using %2.").arg(QString::fromStdString(error), m_source->text()));
            refreshLabel();
            return;
        }
    }
    showError({});
    const bool changed = next != m_current;
    m_current = next;
    refreshLabel();
    if (changed)
        emit configChanged(m_current);
}

void OcioConfigChooser::refreshLabel()
{
    QString text;
    if (!m_current)
        text = tr("no OCIO config");
    else if (m_current != m_startup)
        text = QFileInfo(QString::fromStdString(m_current->source())).fileName();
    else
        text = qEnvironmentVariableIsEmpty("OCIO") ? tr("built-in config") : tr("$OCIO config");
    m_source->setText(text);
    m_source->setToolTip(m_current ? QString::fromStdString(m_current->source()) : QString());
    m_reset->setEnabled(!m_document->ocioConfigPath().isEmpty());
}

} // namespace lookbench::editor
