// The renderer headers bring in libepoxy, which must precede every Qt OpenGL header.
#include "render/tiled_export.h"

#include "editor/viewport/export_image_dialog.h"

#include "editor/viewport/viewport_widget.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>

namespace lookbench::editor {

ExportImageDialog::ExportImageDialog(int width, int height, QWidget* parent)
    : QDialog(parent), m_path(new QLineEdit(this)), m_width(new QSpinBox(this)), m_height(new QSpinBox(this)),
      m_supersample(new QComboBox(this)), m_transparent(new QCheckBox(tr("Transparent background"), this))
{
    setWindowTitle(tr("Export image"));
    auto* form = new QFormLayout(this);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path);
    auto* browseButton = new QPushButton(tr("Browse..."), this);
    pathRow->addWidget(browseButton);
    form->addRow(tr("File"), pathRow);
    for (QSpinBox* side : {m_width, m_height}) {
        side->setRange(1, render::kMaxExportSide);
        side->setSuffix(tr(" px"));
    }
    m_width->setObjectName("exportWidth");
    m_height->setObjectName("exportHeight");
    m_supersample->setObjectName("exportSupersample");
    m_transparent->setObjectName("exportTransparent");
    m_path->setObjectName("exportPath");
    setImageSize(width, height);
    form->addRow(tr("Width"), m_width);
    form->addRow(tr("Height"), m_height);
    for (int n = 1; n <= render::kMaxSupersample; ++n)
        m_supersample->addItem(n == 1 ? tr("Off") : tr("%1 x %1").arg(n), n);
    form->addRow(tr("Supersampling"), m_supersample);
    m_transparent->setToolTip(tr("No background: alpha from the objects' coverage (PNG with straight alpha)"));
    form->addRow(QString(), m_transparent);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        if (!m_path->text().isEmpty())
            accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(browseButton, &QPushButton::clicked, this, &ExportImageDialog::browse);
    connect(m_path, &QLineEdit::textChanged, this, &ExportImageDialog::updateOptions);
    updateOptions();
}

QString ExportImageDialog::path() const { return m_path->text(); }
void ExportImageDialog::setPath(const QString& path) { m_path->setText(path); }
int ExportImageDialog::imageWidth() const { return m_width->value(); }
int ExportImageDialog::imageHeight() const { return m_height->value(); }
int ExportImageDialog::supersample() const { return m_supersample->currentData().toInt(); }
bool ExportImageDialog::transparent() const { return m_transparent->isChecked(); }

void ExportImageDialog::setImageSize(int width, int height)
{
    m_width->setValue(width);
    m_height->setValue(height);
}

void ExportImageDialog::setSupersample(int factor)
{
    m_supersample->setCurrentIndex(std::clamp(factor, 1, render::kMaxSupersample) - 1);
}

void ExportImageDialog::setTransparent(bool on) { m_transparent->setChecked(on); }

void ExportImageDialog::browse()
{
    const QString chosen = QFileDialog::getSaveFileName(
        this, tr("Export image"), m_path->text(), tr("PNG, display-encoded (*.png);;OpenEXR, scene-linear (*.exr)"));
    if (!chosen.isEmpty())
        m_path->setText(chosen);
}

void ExportImageDialog::updateOptions()
{
    const bool png = QFileInfo(m_path->text()).suffix().compare("exr", Qt::CaseInsensitive) != 0;
    m_supersample->setEnabled(png);
    m_transparent->setEnabled(png);
}

QString runTiledPngExport(QWidget* parent, ViewportWidget* viewport, const QString& path, int width, int height,
                          int supersample, bool transparent)
{
    render::ExportSettings settings;
    settings.width = width;
    settings.height = height;
    settings.supersample = supersample;
    settings.transparent = transparent;
    if (const std::string why = render::checkExportSettings(settings); !why.empty())
        return QObject::tr("%1: %2").arg(path, QString::fromStdString(why));
    QProgressDialog progress(QObject::tr("Exporting %1 x %2...").arg(width).arg(height), QObject::tr("Cancel"), 0, 1,
                             parent);
    progress.setWindowModality(Qt::WindowModal); // no edits while the tiles of one scene are drawn
    progress.setMinimumDuration(300);
    return viewport->exportTiledPng(path, settings, [&progress](int done, int total) {
        progress.setMaximum(total);
        progress.setValue(done);
        progress.setLabelText(QObject::tr("Exporting: tile %1 of %2").arg(done).arg(total));
        QApplication::processEvents(); // the UI answers (and Cancel is seen) between tiles
        return !progress.wasCanceled();
    });
}

} // namespace lookbench::editor
