#include "editor/panels/environment_panel.h"

#include "core/data_paths.h"
#include "editor/document/scene_document.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>

namespace lookbench::editor {

QStringList builtInHdris()
{
    const std::filesystem::path dir = dataDirectory();
    if (dir.empty())
        return {};
    QDir hdri(QString::fromStdString((dir / "hdri").string()));
    QStringList result;
    for (const QFileInfo& info : hdri.entryInfoList({"*.exr", "*.hdr"}, QDir::Files, QDir::Name))
        result << info.absoluteFilePath();
    return result;
}

QString defaultHdriPath()
{
    const QStringList all = builtInHdris();
    for (const QString& path : all)
        if (QFileInfo(path).fileName() == QLatin1String("studio.exr"))
            return path;
    return all.isEmpty() ? QString() : all.first();
}

EnvironmentPanel::EnvironmentPanel(SceneDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_hdri(new QComboBox(this)), m_background(new QComboBox(this)),
      m_rotation(new FloatControl(-180, 180, 1, this)), m_exposure(new FloatControl(-10, 10, 2, this)),
      m_intensity(new FloatControl(0, 10, 3, this)), m_blur(new FloatControl(0, 1, 2, this)),
      m_backgroundColor(new ColorButton(this)), m_progress(new QProgressBar(this)), m_status(new QLabel(this)),
      m_splitSun(new QCheckBox(tr("Split sun"), this)), m_sunShadows(new QCheckBox(tr("Sun shadows"), this)),
      m_sun(new QLabel(this)), m_sampledSpecular(new QCheckBox(tr("Sampled specular"), this))
{
    auto* form = new QFormLayout(this);
    for (const QString& path : builtInHdris())
        m_hdri->addItem(QFileInfo(path).completeBaseName(), path);
    auto* open = new QPushButton(tr("Open..."), this);
    auto* browse = new QPushButton(tr("Browse..."), this);
    browse->setObjectName("browseHdris");
    browse->setToolTip(tr("The HDRI browser: thumbnails of the built-in, recent and a folder's HDRIs"));
    auto* hdriButtons = new QHBoxLayout;
    hdriButtons->addWidget(open);
    hdriButtons->addWidget(browse);
    form->addRow(tr("HDRI"), m_hdri);
    form->addRow(QString(), hdriButtons);
    form->addRow(tr("Rotation (deg)"), m_rotation);
    form->addRow(tr("Exposure (EV)"), m_exposure);
    form->addRow(tr("Intensity"), m_intensity);
    m_background->addItem(tr("Environment"), int(BackgroundMode::Environment));
    m_background->addItem(tr("Blurred environment"), int(BackgroundMode::BlurredEnvironment));
    m_background->addItem(tr("Solid colour"), int(BackgroundMode::SolidColor));
    form->addRow(tr("Background"), m_background);
    form->addRow(tr("Blur roughness"), m_blur);
    form->addRow(tr("Background colour"), m_backgroundColor);
    // Issue 22 (docs/hdri-sun.md): the HDRI's sun as a directional light, the rest baked without it.
    m_splitSun->setToolTip(tr("Bake the environment without its sun and light with the sun as a directional "
                              "light of its angular size, casting a shadow"));
    m_sun->setWordWrap(true);
    m_sun->setText(tr("Sun: not detected yet"));
    form->addRow(m_splitSun);
    form->addRow(m_sunShadows);
    form->addRow(m_sun);
    m_sampledSpecular->setObjectName("sampledSpecular");
    m_sampledSpecular->setToolTip(tr("Shade the environment's reflections with 64 samples of the true lobe instead of "
                                     "one prefiltered lookup: closer to the reference at grazing angles and on rough "
                                     "metals (with a sun, split it too), slower (frames drawn while you drag keep "
                                     "the fast lookup)"));
    form->addRow(m_sampledSpecular);
    m_progress->setRange(0, 100);
    m_progress->hide();
    m_status->setWordWrap(true);
    form->addRow(m_progress);
    form->addRow(m_status);

    connect(m_hdri, &QComboBox::activated, this, [this](int index) { chooseHdri(m_hdri->itemData(index).toString()); });
    connect(open, &QPushButton::clicked, this, &EnvironmentPanel::openHdriRequested);
    connect(browse, &QPushButton::clicked, this, &EnvironmentPanel::browseHdrisRequested);
    auto bindFloat = [this](FloatControl* control, const QString& text, const char* key, float EnvironmentSettings::*field) {
        connect(control, &FloatControl::valueEdited, this, [=, this](double v) {
            m_document->edit(text, [&](SceneDescription& d) { d.environment.*field = float(v); },
                             SceneDocument::mergeKeyFor(key));
        });
        connect(control, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
    };
    bindFloat(m_rotation, tr("Rotate environment"), "envRotation", &EnvironmentSettings::rotationDegrees);
    bindFloat(m_exposure, tr("Environment exposure"), "envExposure", &EnvironmentSettings::exposureEV);
    bindFloat(m_intensity, tr("Environment intensity"), "envIntensity", &EnvironmentSettings::intensity);
    bindFloat(m_blur, tr("Background blur"), "envBlur", &EnvironmentSettings::backgroundBlurRoughness);
    connect(m_background, &QComboBox::activated, this, [this](int index) {
        const auto mode = BackgroundMode(m_background->itemData(index).toInt());
        m_document->edit(tr("Background mode"), [&](SceneDescription& d) { d.environment.background = mode; });
    });
    connect(m_backgroundColor, &ColorButton::colorEdited, this, [this](const glm::vec3& c) {
        m_document->edit(tr("Background colour"), [&](SceneDescription& d) { d.environment.backgroundColor = c; },
                         SceneDocument::mergeKeyFor("backgroundColour"));
    });
    connect(m_backgroundColor, &ColorButton::editFinished, this, [this] { m_document->endMerge(); });
    connect(m_splitSun, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(on ? tr("Split sun") : tr("Keep sun in environment"),
                         [&](SceneDescription& d) { d.environment.splitSun = on; });
    });
    connect(m_sunShadows, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(tr("Sun shadows"), [&](SceneDescription& d) { d.environment.sunShadows = on; });
    });
    connect(m_sampledSpecular, &QCheckBox::toggled, this, [this](bool on) {
        m_document->edit(on ? tr("Sampled specular") : tr("Split-sum specular"),
                         [&](SceneDescription& d) { d.options.sampledSpecular = on; });
    });
    const EnvironmentSettings defaults;
    m_rotation->setDefaultValue(double(defaults.rotationDegrees));
    m_exposure->setDefaultValue(double(defaults.exposureEV));
    m_intensity->setDefaultValue(double(defaults.intensity));
    m_blur->setDefaultValue(double(defaults.backgroundBlurRoughness));
    connect(m_document, &SceneDocument::changed, this, &EnvironmentPanel::refresh);
    refresh(kAllSceneParts);
}

void EnvironmentPanel::chooseHdri(const QString& path)
{
    // The default HDRI is stored as "" so a document does not pin an install location.
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const std::string value = absolute == defaultHdriPath() ? std::string() : absolute.toStdString();
    m_document->edit(tr("Environment %1").arg(QFileInfo(path).fileName()),
                     [&](SceneDescription& d) { d.environment.hdriPath = value; });
}

void EnvironmentPanel::offerHdri(const QString& path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (m_hdri->findData(absolute) < 0) {
        const QSignalBlocker block(m_hdri);
        m_hdri->addItem(QFileInfo(absolute).completeBaseName(), absolute);
    }
}

void EnvironmentPanel::forgetHdri(const QString& path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (builtInHdris().contains(absolute))
        return;
    const QSignalBlocker block(m_hdri);
    if (const int index = m_hdri->findData(absolute); index >= 0 && index != m_hdri->currentIndex())
        m_hdri->removeItem(index);
}

void EnvironmentPanel::showBakeProgress(const QString& text, int percent)
{
    m_progress->show();
    m_progress->setValue(percent);
    m_status->setText(text);
}

void EnvironmentPanel::showBakeFinished(const QString& text, bool ok)
{
    m_progress->hide();
    m_status->setStyleSheet(ok ? QString() : QStringLiteral("color: #d04040;"));
    m_status->setText(text);
}

QString EnvironmentPanel::statusText() const
{
    return m_status->text();
}

void EnvironmentPanel::showSunDetection(const QString& text, bool found)
{
    m_sun->setStyleSheet(found ? QString() : QStringLiteral("color: palette(mid);"));
    m_sun->setText(found ? tr("Sun: %1").arg(text) : text.left(1).toUpper() + text.mid(1));
}

QString EnvironmentPanel::sunText() const
{
    return m_sun->text();
}

void EnvironmentPanel::refresh(SceneParts parts)
{
    if (parts & ScenePart::Options) {
        const QSignalBlocker block(m_sampledSpecular);
        m_sampledSpecular->setChecked(m_document->scene().options.sampledSpecular);
    }
    if (!(parts & ScenePart::Environment))
        return;
    const EnvironmentSettings& env = m_document->scene().environment;
    const QString path = env.hdriPath.empty() ? defaultHdriPath() : QString::fromStdString(env.hdriPath);
    {
        const QSignalBlocker block(m_hdri);
        int index = m_hdri->findData(path);
        if (index < 0 && !path.isEmpty()) {
            m_hdri->addItem(QFileInfo(path).completeBaseName(), path);
            index = m_hdri->count() - 1;
        }
        m_hdri->setCurrentIndex(index);
        const QSignalBlocker blockBackground(m_background);
        m_background->setCurrentIndex(m_background->findData(int(env.background)));
    }
    m_rotation->setValue(double(env.rotationDegrees));
    m_exposure->setValue(double(env.exposureEV));
    m_intensity->setValue(double(env.intensity));
    m_blur->setValue(double(env.backgroundBlurRoughness));
    m_blur->setEnabled(env.background == BackgroundMode::BlurredEnvironment);
    m_backgroundColor->setLinearColor(env.backgroundColor);
    m_backgroundColor->setEnabled(env.background == BackgroundMode::SolidColor);
    const QSignalBlocker blockSplit(m_splitSun), blockShadows(m_sunShadows);
    m_splitSun->setChecked(env.splitSun);
    m_sunShadows->setChecked(env.sunShadows);
    m_sunShadows->setEnabled(env.splitSun);
}

} // namespace lookbench::editor
