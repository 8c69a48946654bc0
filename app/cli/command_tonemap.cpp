// lookbench tonemap: runs the GPU display pass on an image (CONVENTIONS.md, "Display").
// OUT.exr holds the tonemapped linear values before display encoding, OUT.png the encoded 8-bit image.
#include "cli/cli_support.h"
#include "cli/commands.h"

#include "core/file_names.h"
#include "display/display_image.h"
#include "math/tonemap.h"

#include <cstdio>
#include <filesystem>

namespace lookbench::cli {
namespace {
const QString kCommand = "tonemap";

QString tonemapperList()
{
    QStringList names;
    for (Tonemapper t : allTonemappers())
        names << QString::fromUtf8(tonemapperName(t).data(), qsizetype(tonemapperName(t).size()));
    return names.join(", ");
}

std::optional<DisplayView> viewFromName(const QString& name)
{
    if (name == "image")
        return DisplayView::Image;
    if (name == "false-colour" || name == "false-color")
        return DisplayView::FalseColour;
    if (name == "clipping")
        return DisplayView::Clipping;
    return std::nullopt;
}
} // namespace

int runTonemap(const QStringList& args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("IN", "Scene-linear image (.exr, .hdr, .tif; .png/.jpg are decoded from sRGB).");
    parser.addPositionalArgument("OUT", "Result: .exr (tonemapped linear, before encoding) or .png (encoded 8-bit).");
    parser.addOption({"tonemapper", "One of: " + tonemapperList() + " (default pbr-neutral).", "NAME"});
    parser.addOption({"exposure", "Exposure in stops, a 2^EV multiplier (default 0).", "EV"});
    parser.addOption({"white-point", "White point of reinhard-extended (default 4).", "W"});
    parser.addOption({"gamma", "Encode with a pure power 1/G, G in [1, 2.2], instead of sRGB piecewise.", "G"});
    parser.addOption({"mode", "image (default), false-colour (stops around 0.18) or clipping.", "MODE"});
    parser.addOption({"ocio", "OCIO config file (default: $OCIO, else Lookbench's own).", "CONFIG"});
    parser.addOption({"display", "OCIO display: an OCIO display/view replaces tonemapper and encoding.", "D"});
    parser.addOption({"view", "OCIO view of --display (default: the display's default view).", "V"});
    parser.addOption({"look", "OCIO look applied in the view (default: the view's own).", "LOOK"});
    if (auto exit = parseOrExit(parser, kCommand, args,
                                "Tonemap an image with the GPU display pass: exposure, tonemapper, display encoding "
                                "(or an OCIO display/view).", true))
        return *exit;
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 2)
        return fail(kCommand, "expected IN and OUT (see 'lookbench tonemap --help')");
    const std::string inPath = positional[0].toStdString();
    const std::string outPath = positional[1].toStdString();
    const std::string extension = lowerExtension(outPath);
    const bool writeExrOut = extension == ".exr";
    if (!writeExrOut && extension != ".png")
        return fail(kCommand, QString::fromStdString(outPath) + ": the output must be .exr or .png");
    if (!checkOutputOrReport(kCommand, positional[1]))
        return 1;

    DisplaySettings settings;
    if (parser.isSet("tonemapper")) {
        const auto t = tonemapperFromName(parser.value("tonemapper").toStdString());
        if (!t)
            return fail(kCommand, "unknown tonemapper '" + parser.value("tonemapper") + "' (one of: " +
                                      tonemapperList() + ")");
        settings.tonemapper = *t;
    }
    const auto exposure = doubleOption(parser, "exposure", 0.0, -30.0, 30.0, kCommand);
    const auto white = doubleOption(parser, "white-point", settings.whitePoint, 1e-3, 1e6, kCommand);
    const auto gamma = doubleOption(parser, "gamma", settings.gamma, tonemap::kMinGamma, tonemap::kMaxGamma, kCommand);
    if (!exposure || !white || !gamma)
        return 1;
    settings.exposureEV = float(*exposure);
    settings.whitePoint = float(*white);
    if (parser.isSet("gamma")) {
        settings.encoding = DisplayEncoding::Gamma;
        settings.gamma = float(*gamma);
    }
    if (parser.isSet("mode")) {
        const auto view = viewFromName(parser.value("mode"));
        if (!view)
            return fail(kCommand, "--mode must be image, false-colour or clipping, got '" + parser.value("mode") + "'");
        settings.view = *view;
    }
    settings.encode = !writeExrOut;

    const bool useOcio = parser.isSet("display") || parser.isSet("view") || parser.isSet("look");
    if ((parser.isSet("view") || parser.isSet("look")) && !parser.isSet("display"))
        return fail(kCommand, "--view and --look need --display");
    if (useOcio && parser.isSet("gamma"))
        return fail(kCommand, "--gamma is the built-in encoding; an OCIO --display does its own");

    std::string error;
    HdrLoadReport report;
    // Every pixel is kept (the display pass runs in tiles), and the image is no environment.
    const auto image = loadHdri(inPath, &report, &error, HdrLoadOptions{0, false});
    if (!image)
        return fail(kCommand, QString::fromStdString(error));
    for (const auto& note : report.notes)
        std::fprintf(stderr, "lookbench tonemap: %s: %s\n", inPath.c_str(), note.c_str());

    auto context = createContextOrReport(kCommand);
    if (!context)
        return 1;
    DisplayImage result;
    {
        ShaderLibrary shaders;
        DisplayPass pass(shaders);
        if (parser.isSet("ocio") || useOcio) {
            auto config = parser.isSet("ocio") ? OcioConfig::loadFile(parser.value("ocio").toStdString(), &error)
                                               : OcioConfig::startup(&error);
            if (!config)
                return fail(kCommand, QString::fromStdString(error));
            pass.setOcioConfig(config);
            if (useOcio || parser.isSet("ocio")) {
                settings.encoding = DisplayEncoding::Ocio;
                settings.ocioDisplay = parser.isSet("display") ? parser.value("display").toStdString()
                                                               : config->defaultDisplay();
                settings.ocioView = parser.isSet("view") ? parser.value("view").toStdString()
                                                         : config->defaultView(settings.ocioDisplay);
                settings.ocioLook = parser.value("look").toStdString();
            }
        }
        auto rendered = renderDisplayImage(pass, *image, {DisplayPane{0.0f, 1.0f, 0.0f, 1.0f, settings}}, &error);
        if (!rendered)
            return fail(kCommand, QString::fromStdString(inPath + ": " + error));
        result = std::move(*rendered);
    }

    const std::string written =
        writeExrOut ? writeExr(outPath, result.width, result.height, result.rgb.data(), false,
                               {{"lookbench:tonemapper", settings.encoding == DisplayEncoding::Ocio
                                                             ? "ocio " + settings.ocioDisplay + " / " + settings.ocioView
                                                             : std::string(tonemapperName(settings.tonemapper))},
                                {"lookbench:exposureEV", std::to_string(settings.exposureEV)}})
                    : writePng8(outPath, result.width, result.height, result.rgb.data());
    if (!written.empty())
        return fail(kCommand, QString::fromStdString(written));

    const std::string how = settings.encoding == DisplayEncoding::Ocio
                                ? "OCIO " + settings.ocioDisplay + " / " + settings.ocioView +
                                      (settings.ocioLook.empty() ? "" : " look " + settings.ocioLook)
                                : std::string(tonemapperName(settings.tonemapper));
    std::printf("%s (%d x %d) -> %s: %s, exposure %+.2f EV, display pass %.3f ms (wall clock, glFinish to glFinish)\n", inPath.c_str(),
                result.width, result.height, outPath.c_str(), how.c_str(), settings.exposureEV, result.wallMilliseconds);
    return 0;
}

} // namespace lookbench::cli
