// lookbench report: error against run time of the bake's sample counts and methods (CSV + PNG plot).
#include "cli/cli_support.h"
#include "cli/commands.h"

#include "ibl/accuracy_sweep.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QTextStream>

#include <cmath>
#include <cstdio>
#include <map>

namespace lookbench::cli {
namespace {

bool writeCsv(const QString& path, const std::vector<SweepPoint>& points)
{
    QSaveFile file(path); // atomic: written beside, renamed on commit()
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return false;
    QTextStream out(&file);
    out << "pass,method,samples,ms,max_abs_error,rms_error,max_rel_error,default\n";
    for (const auto& p : points)
        out << QString::fromStdString(p.pass) << ',' << QString::fromStdString(p.method) << ',' << p.samples << ','
            << p.ms << ',' << p.maxAbsError << ',' << p.rmsError << ',' << p.maxRelError << ','
            << (p.isDefault ? 1 : 0) << '\n';
    out.flush();
    return file.commit();
}

// One panel per pass: log10(ms) against log10(error), a line per method, the default ringed.
bool writePlot(const QString& path, const std::vector<SweepPoint>& points, const QString& title)
{
    const std::vector<std::string> passes{"prefilter", "irradiance", "brdf_lut"};
    const int panelW = 520, panelH = 400, margin = 60;
    QImage image(panelW * int(passes.size()), panelH + 40, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.drawText(QRect(0, 0, image.width(), 30), Qt::AlignCenter, title);
    const QColor colors[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44)};
    for (size_t pi = 0; pi < passes.size(); ++pi) {
        std::map<std::string, std::vector<const SweepPoint*>> series;
        double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
        for (const auto& p : points)
            if (p.pass == passes[pi]) {
                const double err = passes[pi] == "brdf_lut" ? p.maxAbsError : p.maxRelError;
                if (p.ms <= 0 || err <= 0)
                    continue;
                series[p.method].push_back(&p);
                minX = std::min(minX, std::log10(p.ms));
                maxX = std::max(maxX, std::log10(p.ms));
                minY = std::min(minY, std::log10(err));
                maxY = std::max(maxY, std::log10(err));
            }
        if (series.empty())
            continue;
        minX = std::floor(minX);
        maxX = std::max(minX + 1, std::ceil(maxX));
        minY = std::floor(minY);
        maxY = std::max(minY + 1, std::ceil(maxY));
        const QRect plot(int(pi) * panelW + margin, 40 + 20, panelW - margin - 20, panelH - margin - 20);
        auto toPixel = [&](double ms, double err) {
            return QPointF(plot.left() + (std::log10(ms) - minX) / (maxX - minX) * plot.width(),
                           plot.bottom() - (std::log10(err) - minY) / (maxY - minY) * plot.height());
        };
        painter.setPen(Qt::black);
        painter.drawRect(plot);
        for (int e = int(minX); e <= int(maxX); ++e) {
            const double x = plot.left() + (e - minX) / (maxX - minX) * plot.width();
            painter.setPen(QColor(220, 220, 220));
            painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
            painter.setPen(Qt::black);
            painter.drawText(QPointF(x - 14, plot.bottom() + 16), QString("1e%1").arg(e));
        }
        for (int e = int(minY); e <= int(maxY); ++e) {
            const double y = plot.bottom() - (e - minY) / (maxY - minY) * plot.height();
            painter.setPen(QColor(220, 220, 220));
            painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
            painter.setPen(Qt::black);
            painter.drawText(QPointF(plot.left() - 42, y + 4), QString("1e%1").arg(e));
        }
        const QString yLabel = passes[pi] == "brdf_lut" ? "max abs error" : "max relative error";
        painter.drawText(QRect(plot.left(), plot.bottom() + 20, plot.width(), 20), Qt::AlignCenter,
                         QString::fromStdString(passes[pi]) + ": " + yLabel + " vs GPU ms (ringed: default)");
        int ci = 0;
        for (const auto& [method, pts] : series) {
            const QColor color = colors[ci % 3];
            painter.setPen(QPen(color, 2));
            const double err0 = passes[pi] == "brdf_lut" ? pts[0]->maxAbsError : pts[0]->maxRelError;
            QPointF previous = toPixel(pts[0]->ms, err0);
            for (const SweepPoint* p : pts) {
                const QPointF q = toPixel(p->ms, passes[pi] == "brdf_lut" ? p->maxAbsError : p->maxRelError);
                painter.drawLine(previous, q);
                painter.drawEllipse(q, 3, 3);
                painter.drawText(q + QPointF(5, -5), QString::number(p->samples));
                if (p->isDefault)
                    painter.drawEllipse(q, 9, 9);
                previous = q;
            }
            painter.drawText(QPointF(plot.right() - 170, plot.top() + 18 + 16 * ci), QString::fromStdString(method));
            ++ci;
        }
    }
    painter.end();
    return image.save(path, "PNG");
}

} // namespace

int runReport(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addOption({"hdri", "Lat-long HDRI to measure with.", "FILE"});
    parser.addOption({"out", "Folder for accuracy.csv and accuracy.png (default: report).", "DIR", "report"});
    parser.addOption({"quick", "Fewer points (16 to 256 samples), for a fast look."});
    if (auto exit = parseOrExit(parser, "report", args,
                                "Sweep prefilter and LUT sample counts and the irradiance method; write error "
                                "against run time as CSV and a PNG plot, marking the defaults."))
        return *exit;
    if (!parser.isSet("hdri"))
        return fail("report", "--hdri FILE is required (see 'lookbench report --help')");
    const std::string hdri = parser.value("hdri").toStdString();
    std::string error;
    HdrLoadReport load;
    const auto image = loadHdri(hdri, &load, &error);
    if (!image)
        return fail("report", QString::fromStdString(error));
    const QString out = parser.value("out");
    if (!QDir().mkpath(out))
        return fail("report", out + ": cannot create folder");
    auto context = createContextOrReport("report");
    if (!context)
        return 1;
    SweepOptions options;
    if (parser.isSet("quick")) {
        options.prefilterSamples = {16, 64, 256};
        options.lutSamples = {64, 1024};
        options.irradianceSourceSizes = {16, 32};
    }
    options.progress = [](const std::string& line) { std::printf("  %s\n", line.c_str()); std::fflush(stdout); };
    try {
        ShaderLibrary shaders;
        IblBaker baker(shaders);
        std::printf("Measuring %s on %s\n", hdri.c_str(), context->rendererName().c_str());
        const auto points = sweepBakeAccuracy(baker, *image, options);
        if (!writeCsv(out + "/accuracy.csv", points))
            return fail("report", out + "/accuracy.csv: cannot write");
        const QString title = QString("Lookbench bake accuracy vs time: %1 on %2")
                                  .arg(QString::fromStdString(hdri), QString::fromStdString(context->rendererName()));
        if (!writePlot(out + "/accuracy.png", points, title))
            return fail("report", out + "/accuracy.png: cannot write");
        std::printf("Wrote %s/accuracy.csv and %s/accuracy.png\n", qPrintable(out), qPrintable(out));
    } catch (const ShaderError& e) {
        return fail("report", e.what());
    }
    return 0;
}

} // namespace lookbench::cli
