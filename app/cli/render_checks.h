#pragma once
// The options of `lookbench render` that let a render be checked against geometry (issue 22):
// --ground and --light-position (scene, through RenderRequest), --aov (a ray-cast AOV as float EXR,
// render/aov_image.h) and --reference --spp N (the Monte Carlo reference as a still,
// render/reference_renderer.h). command_render.cpp calls these in a few small blocks.

#include "cli/render_inputs.h"
#include "render/aov_image.h"

#include <QCommandLineParser>
#include <QString>

#include <optional>

namespace lookbench {
class SceneRenderer;
class ShaderLibrary;
}
namespace lookbench::render {
class OffscreenFrame;
}

namespace lookbench::cli {

struct RenderChecks {
    std::optional<render::AovKind> aov;
    bool reference = false;
    int samplesPerPixel = 256; // --spp
};

void addRenderCheckOptions(QCommandLineParser& parser);
// Reads the options into `request` and `checks`; returns the exit status on a usage error (printed).
// `format` is the output's lower-case suffix ("png", "exr").
std::optional<int> readRenderCheckOptions(const QCommandLineParser& parser, const std::string& format,
                                          RenderRequest& request, RenderChecks& checks);

// --aov: casts the AOV of `inputs` and writes it to `out` (needs no GL). Returns the exit status.
int writeAovImage(const RenderInputs& inputs, render::AovKind kind, int width, int height, const QString& out);

// --reference: accumulates the reference of `scene` into `frame` until --spp samples per pixel, prints
// samples, time and the RMS against the real-time frame, and writes `out` (EXR: the scene-linear
// mean times 2^exposure as 32-bit float; PNG: the display of it). Throws what the renderer throws.
int renderReferenceStill(ShaderLibrary& shaders, SceneRenderer& renderer, const RenderInputs& inputs,
                         const RenderChecks& checks, render::OffscreenFrame& frame, const std::string& format,
                         const QString& out);

} // namespace lookbench::cli
