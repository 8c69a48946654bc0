#include "editor/panels/display_panel.h"

#include "editor/widgets/display_names.h"

#include "core/display_settings.h"
#include "display/ocio_config.h"
#include "editor/document/scene_document.h"
#include "editor/panels/ocio_config_chooser.h"
#include "editor/widgets/float_control.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>

namespace lookbench::editor {
namespace {
void selectData(QComboBox* box, const QVariant& data)
{
    const QSignalBlocker block(box);
    box->setCurrentIndex(box->findData(data));
}

void addTonemappers(QComboBox* box)
{
    for (Tonemapper t : allTonemappers())
        box->addItem(tonemapperLabel(t), int(t)); // readable; the identifier stays in files and the CLI
}

void addViews(QComboBox* box)
{
    box->addItem(QObject::tr("Image"), int(DisplayView::Image));
    box->addItem(QObject::tr("False colour (stops)"), int(DisplayView::FalseColour));
    box->addItem(QObject::tr("Clipping"), int(DisplayView::Clipping));
}
} // namespace

DisplayPanel::DisplayPanel(SceneDocument* document, std::shared_ptr<const OcioConfig> ocio, QWidget* parent)
    : QWidget(parent), m_document(document), m_ocio(std::move(ocio)), m_exposure(new FloatControl(-10, 10, 2, this)),
      m_tonemapper(new QComboBox(this)), m_whitePoint(new FloatControl(1, 20, 2, this)), m_encoding(new QComboBox(this)),
      m_gamma(new FloatControl(1, 3, 2, this)), m_ocioDisplay(new QComboBox(this)), m_ocioView(new QComboBox(this)),
      m_ocioLook(new QComboBox(this)), m_viewMode(new QComboBox(this)),
      m_chooser(new OcioConfigChooser(document, m_ocio, this))
{
    m_ocio = m_chooser->current(); // the look's own config, when it names one that loads
    auto* form = new QFormLayout(this);
    form->addRow(tr("Exposure (EV)"), m_exposure);
    addTonemappers(m_tonemapper);
    form->addRow(tr("Tonemapper"), m_tonemapper);
    form->addRow(tr("White point"), m_whitePoint);
    m_encoding->addItem(tr("sRGB"), int(DisplayEncoding::Srgb));
    m_encoding->addItem(tr("Gamma"), int(DisplayEncoding::Gamma));
    form->addRow(tr("Encoding"), m_encoding);
    form->addRow(tr("Gamma"), m_gamma);
    form->addRow(tr("OCIO config"), m_chooser);
    form->addRow(tr("OCIO display"), m_ocioDisplay);
    form->addRow(tr("OCIO view"), m_ocioView);
    form->addRow(tr("OCIO look"), m_ocioLook);
    addViews(m_viewMode);
    form->addRow(tr("View"), m_viewMode);
    form->addRow(buildCompareSection());
    fillOcioLists();
    connect(m_chooser, &OcioConfigChooser::configChanged, this, [this](std::shared_ptr<const OcioConfig> config) {
        m_ocio = std::move(config);
        fillOcioLists();
        refresh(kAllSceneParts);
        emit ocioConfigChanged(m_ocio);
    });

    connect(m_exposure, &FloatControl::valueEdited, this, [this](double v) {
        m_document->edit(tr("Display exposure"), [&](SceneDescription& d) { d.display.exposureEV = float(v); },
                         SceneDocument::mergeKeyFor("displayExposure"));
    });
    connect(m_whitePoint, &FloatControl::valueEdited, this, [this](double v) {
        m_document->edit(tr("White point"), [&](SceneDescription& d) { d.display.whitePoint = float(v); },
                         SceneDocument::mergeKeyFor("whitePoint"));
    });
    connect(m_gamma, &FloatControl::valueEdited, this, [this](double v) {
        m_document->edit(tr("Display gamma"), [&](SceneDescription& d) { d.display.gamma = float(v); },
                         SceneDocument::mergeKeyFor("displayGamma"));
    });
    for (FloatControl* c : {m_exposure, m_whitePoint, m_gamma})
        connect(c, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
    connect(m_tonemapper, &QComboBox::activated, this, [this](int i) {
        const auto t = Tonemapper(m_tonemapper->itemData(i).toInt());
        m_document->edit(tr("Tonemapper"), [&](SceneDescription& d) { d.display.tonemapper = t; });
    });
    connect(m_viewMode, &QComboBox::activated, this, [this](int i) {
        const auto v = DisplayView(m_viewMode->itemData(i).toInt());
        m_document->edit(tr("Display view"), [&](SceneDescription& d) { d.display.view = v; });
    });
    connect(m_encoding, &QComboBox::activated, this, [this](int i) {
        const auto e = DisplayEncoding(m_encoding->itemData(i).toInt());
        m_document->edit(tr("Display encoding"), [&](SceneDescription& d) {
            d.display.encoding = e;
            // Choosing OCIO with nothing chosen yet starts on the config's default display and view.
            if (e == DisplayEncoding::Ocio && m_ocio && d.display.ocioDisplay.empty()) {
                d.display.ocioDisplay = m_ocio->defaultDisplay();
                d.display.ocioView = m_ocio->defaultView(d.display.ocioDisplay);
            }
        });
    });
    connect(m_ocioDisplay, &QComboBox::activated, this, [this](int i) {
        const std::string display = m_ocioDisplay->itemData(i).toString().toStdString();
        m_document->edit(tr("OCIO display"), [&](SceneDescription& d) {
            d.display.ocioDisplay = display;
            d.display.ocioView = m_ocio->defaultView(display);
        });
    });
    connect(m_ocioView, &QComboBox::activated, this, [this](int i) {
        const std::string view = m_ocioView->itemData(i).toString().toStdString();
        m_document->edit(tr("OCIO view"), [&](SceneDescription& d) { d.display.ocioView = view; });
    });
    connect(m_ocioLook, &QComboBox::activated, this, [this](int i) {
        const std::string look = m_ocioLook->itemData(i).toString().toStdString();
        m_document->edit(tr("OCIO look"), [&](SceneDescription& d) { d.display.ocioLook = look; });
    });
    // Double-click on a slider resets it (issue 19).
    m_exposure->setDefaultValue(double(DisplaySettings{}.exposureEV));
    m_whitePoint->setDefaultValue(double(DisplaySettings{}.whitePoint));
    m_gamma->setDefaultValue(double(DisplaySettings{}.gamma));
    connect(m_document, &SceneDocument::changed, this, &DisplayPanel::refresh);
    refresh(kAllSceneParts);
}

void DisplayPanel::fillOcioLists()
{
    const QSignalBlocker blockDisplay(m_ocioDisplay), blockLook(m_ocioLook), blockEncoding(m_encoding);
    m_ocioDisplay->clear();
    m_ocioLook->clear();
    const int ocioEntry = m_encoding->findData(int(DisplayEncoding::Ocio));
    if (ocioEntry >= 0 && !m_ocio)
        m_encoding->removeItem(ocioEntry);
    if (!m_ocio)
        return;
    if (ocioEntry < 0)
        m_encoding->addItem(tr("OCIO display / view"), int(DisplayEncoding::Ocio));
    for (const std::string& d : m_ocio->displays())
        m_ocioDisplay->addItem(QString::fromStdString(d), QString::fromStdString(d));
    m_ocioLook->addItem(tr("(view's own)"), QString());
    for (const std::string& l : m_ocio->looks())
        m_ocioLook->addItem(QString::fromStdString(l), QString::fromStdString(l));
}

QWidget* DisplayPanel::buildCompareSection()
{
    auto* group = new QGroupBox(tr("Compare"), this);
    auto* form = new QFormLayout(group);
    m_compareMode = new QComboBox(group);
    m_compareMode->addItem(tr("Off"), int(CompareView::Mode::Off));
    m_compareMode->addItem(tr("Wipe (2 panes)"), int(CompareView::Mode::Wipe));
    m_compareMode->addItem(tr("Quad (4 panes)"), int(CompareView::Mode::Quad));
    form->addRow(tr("Mode"), m_compareMode);
    m_compareDivider = new FloatControl(0, 1, 3, group);
    form->addRow(tr("Divider"), m_compareDivider);
    connect(m_compareMode, &QComboBox::activated, this, [this](int i) {
        const auto mode = CompareView::Mode(m_compareMode->itemData(i).toInt());
        m_document->edit(tr("Comparison mode"), [&](SceneDescription& d) { d.compare.mode = mode; });
    });
    connect(m_compareDivider, &FloatControl::valueEdited, this, [this](double v) {
        m_document->edit(tr("Move comparison divider"), [&](SceneDescription& d) { d.compare.divider = float(v); },
                         SceneDocument::mergeKeyFor("compareDivider"));
    });
    connect(m_compareDivider, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });

    for (size_t i = 0; i < m_panes.size(); ++i) {
        PaneControls& p = m_panes[i];
        p.row = new QWidget(group);
        auto* rowForm = new QFormLayout(p.row);
        rowForm->setContentsMargins(0, 0, 0, 0);
        p.tonemapper = new QComboBox(p.row);
        addTonemappers(p.tonemapper);
        p.exposure = new FloatControl(-10, 10, 2, p.row);
        p.view = new QComboBox(p.row);
        addViews(p.view);
        rowForm->addRow(tr("Tonemapper"), p.tonemapper);
        rowForm->addRow(tr("Exposure (EV)"), p.exposure);
        rowForm->addRow(tr("View"), p.view);
        form->addRow(new QLabel(tr("Pane %1").arg(QChar('B' + int(i))), group));
        form->addRow(p.row);
        const QByteArray exposureKey = "compareExposure" + QByteArray::number(qsizetype(i));
        connect(p.tonemapper, &QComboBox::activated, this, [this, i](int index) {
            const auto t = Tonemapper(m_panes[i].tonemapper->itemData(index).toInt());
            m_document->edit(tr("Pane tonemapper"),
                             [&](SceneDescription& d) { d.compare.otherPanes[i].tonemapper = t; });
        });
        connect(p.view, &QComboBox::activated, this, [this, i](int index) {
            const auto v = DisplayView(m_panes[i].view->itemData(index).toInt());
            m_document->edit(tr("Pane view"), [&](SceneDescription& d) { d.compare.otherPanes[i].view = v; });
        });
        connect(p.exposure, &FloatControl::valueEdited, this, [this, i, exposureKey](double v) {
            m_document->edit(tr("Pane exposure"),
                             [&](SceneDescription& d) { d.compare.otherPanes[i].exposureEV = float(v); },
                             SceneDocument::mergeKeyFor(exposureKey.constData()));
        });
        connect(p.exposure, &FloatControl::editFinished, this, [this] { m_document->endMerge(); });
    }
    return group;
}

void DisplayPanel::refreshCompare()
{
    const CompareView& c = m_document->scene().compare;
    selectData(m_compareMode, int(c.mode));
    m_compareDivider->setValue(double(c.divider));
    m_compareDivider->setEnabled(c.mode == CompareView::Mode::Wipe);
    const size_t shown = c.mode == CompareView::Mode::Wipe ? 1 : c.mode == CompareView::Mode::Quad ? 3 : 0;
    for (size_t i = 0; i < m_panes.size(); ++i) {
        const DisplaySettings& s = c.otherPanes[i];
        selectData(m_panes[i].tonemapper, int(s.tonemapper));
        selectData(m_panes[i].view, int(s.view));
        m_panes[i].exposure->setValue(double(s.exposureEV));
        m_panes[i].row->setEnabled(i < shown);
    }
}

void DisplayPanel::fillOcioViews(const std::string& display)
{
    const QSignalBlocker block(m_ocioView);
    m_ocioView->clear();
    if (!m_ocio || display.empty())
        return;
    for (const std::string& v : m_ocio->views(display))
        m_ocioView->addItem(QString::fromStdString(v), QString::fromStdString(v));
}

void DisplayPanel::refresh(SceneParts parts)
{
    if (!(parts & ScenePart::Display))
        return;
    const DisplaySettings& d = m_document->scene().display;
    m_exposure->setValue(double(d.exposureEV));
    m_whitePoint->setValue(double(d.whitePoint));
    m_gamma->setValue(double(d.gamma));
    selectData(m_tonemapper, int(d.tonemapper));
    selectData(m_encoding, int(d.encoding));
    selectData(m_viewMode, int(d.view));
    fillOcioViews(d.ocioDisplay);
    selectData(m_ocioDisplay, QString::fromStdString(d.ocioDisplay));
    selectData(m_ocioView, QString::fromStdString(d.ocioView));
    selectData(m_ocioLook, QString::fromStdString(d.ocioLook));
    const bool ocio = d.encoding == DisplayEncoding::Ocio;
    // An OCIO view replaces the tonemapper and the encoding, so their controls step aside.
    m_tonemapper->setEnabled(!ocio);
    m_whitePoint->setEnabled(!ocio && d.tonemapper == Tonemapper::ReinhardExtended);
    m_gamma->setEnabled(d.encoding == DisplayEncoding::Gamma);
    for (QComboBox* box : {m_ocioDisplay, m_ocioView, m_ocioLook})
        box->setEnabled(ocio);
    refreshCompare();
}

} // namespace lookbench::editor
