#pragma once
// Loads a glTF 2.0 model (.gltf with embedded or external buffers and images, or .glb) into
// ModelData. Plain C++ and thread-safe: the editor runs it off the UI thread (QtConcurrent) with a
// progress callback and a cancel flag, and hands the result to SceneRenderer::setModel.
//
// What loads: the default scene (else the first), its node hierarchy flattened into instances, the
// meshes and primitives it uses (triangles, strips and fans as triangle lists; points and lines as
// point and line lists), the materials those use and the images those name. Broken parts are
// skipped and listed in ModelData::warnings; the load fails only when nothing usable is left or the
// file itself is unusable.

#include "gltf/model_data.h"

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lookbench {

struct GltfLoadOptions {
    // Generate MikkTSpace-equivalent tangents for primitives whose material has a normal map and
    // whose file has no (usable) TANGENT. Primitives without a normal map never get tangents.
    bool generateTangentsForNormalMaps = true;
    // Called with the fraction done in [0, 1], from the loading thread; may be empty.
    std::function<void(float)> progress;
    // Polled between steps; when it becomes true the load stops with "<file>: loading was cancelled".
    const std::atomic<bool>* cancel = nullptr;
    // Limits that keep a hostile or corrupt file from exhausting memory; exceeding them is an error
    // for the file or a skipped part.
    size_t maxFileBytes = size_t(2) << 30;           // the .gltf / .glb itself
    size_t maxVerticesPerPrimitive = size_t(1) << 26; // 67 M
    size_t maxIndicesPerPrimitive = size_t(3) << 26;
    size_t maxTotalVertices = size_t(1) << 27;       // over all primitives
    size_t maxInstances = size_t(1) << 20;
    int maxNodeDepth = 256;
    int maxTextureSize = 16384;                      // per side
};

// Warnings alike but for numbers and quoted names beyond the first `keepPerShape` are dropped and
// counted in one line after the last kept one: "... and 199997 more like it". Exact repeats go.
void collapseRepeatedWarnings(std::vector<std::string>& warnings, size_t keepPerShape = 3);

// On failure returns nullopt and sets *error to "<file>: <what is wrong>" (error may be null).
std::optional<ModelData> loadGltf(const std::string& path, const GltfLoadOptions& options, std::string* error);

} // namespace lookbench
