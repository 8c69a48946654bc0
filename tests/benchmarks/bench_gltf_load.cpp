// loadGltf on a generated 1M-triangle .glb, plus the bounds framing the editor does right after.
// Issue 6 asks for under 2 s of CPU on the team machine. Run:
//   build/tests/bench_gltf_load --benchmark_repetitions=5 --benchmark_report_aggregates_only
// Variants: with file normals; without (computed); with a normal map (tangents generated).
#include "gltf/gltf_loader.h"
#include "support/test_support.h"
#include "../math/test_gltf_fixtures.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

using namespace lookbench;
using namespace gltftest;

namespace {

constexpr int kGrid = 709; // 709 x 709 vertices: 2 * 708^2 = 1,002,528 triangles

// A wavy height field, so normals and tangents are not all equal.
std::string writeGrid(const test::TempDir& dir, const std::string& name, bool normals, bool normalMap)
{
    std::vector<float> pos, nrm, uv;
    pos.reserve(size_t(kGrid) * kGrid * 3);
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            const float x = float(j) / (kGrid - 1), z = float(i) / (kGrid - 1);
            const float y = 0.05f * std::sin(20.0f * x) * std::cos(15.0f * z);
            pos.insert(pos.end(), {x, y, z});
            const float dx = 0.05f * 20.0f * std::cos(20.0f * x) * std::cos(15.0f * z);
            const float dz = -0.05f * 15.0f * std::sin(20.0f * x) * std::sin(15.0f * z);
            const float len = std::sqrt(dx * dx + 1.0f + dz * dz);
            nrm.insert(nrm.end(), {-dx / len, 1.0f / len, -dz / len});
            uv.insert(uv.end(), {x * 4.0f, z * 4.0f});
        }
    std::vector<std::uint32_t> idx;
    idx.reserve(size_t(kGrid - 1) * (kGrid - 1) * 6);
    for (int i = 0; i + 1 < kGrid; ++i)
        for (int j = 0; j + 1 < kGrid; ++j) {
            const std::uint32_t a = std::uint32_t(i * kGrid + j), b = a + 1, c = a + kGrid, d = c + 1;
            idx.insert(idx.end(), {a, c, b, b, c, d});
        }
    Builder bld;
    json prim = {{"attributes", {{"POSITION", bld.addFloats(pos, "VEC3", 3)}, {"TEXCOORD_0", bld.addFloats(uv, "VEC2", 2)}}}};
    if (normals)
        prim["attributes"]["NORMAL"] = bld.addFloats(nrm, "VEC3", 3);
    const int view = bld.addView(idx.data(), idx.size() * 4);
    prim["indices"] = bld.add("accessors", {{"bufferView", view}, {"componentType", 5125}, {"count", idx.size()},
                                            {"type", "SCALAR"}});
    if (normalMap) {
        writePng(dir.file("flat_normal.png"), 2, 2, std::vector<std::uint8_t>(16, 128));
        bld.add("images", {{"uri", "flat_normal.png"}});
        bld.add("textures", {{"source", 0}});
        bld.add("materials", {{"normalTexture", {{"index", 0}}}});
        prim["material"] = 0;
    }
    bld.addMesh({prim}, "Grid");
    bld.addNode({{"mesh", 0}});
    bld.addScene({0});
    return bld.write(dir.path(), name, Container::Glb);
}

void loadAndFrame(benchmark::State& state, bool normals, bool normalMap)
{
    static test::TempDir dir; // generated once per process
    const std::string path = writeGrid(dir, "grid_" + std::to_string(normals) + std::to_string(normalMap), normals,
                                       normalMap);
    size_t triangles = 0, gpuBytes = 0;
    for (auto _ : state) {
        std::string error;
        auto model = loadGltf(path, {}, &error);
        if (!model) {
            state.SkipWithError(error.c_str());
            return;
        }
        const ModelFraming framing = frameModel(*model, 40.0f);
        benchmark::DoNotOptimize(framing);
        triangles = model->triangleCount();
        gpuBytes = model->gpuBytesEstimate();
    }
    state.counters["triangles"] = double(triangles);
    state.counters["gpu_MiB"] = double(gpuBytes) / (1024.0 * 1024.0);
}

void BM_LoadGlb1M_FileNormals(benchmark::State& s) { loadAndFrame(s, true, false); }
void BM_LoadGlb1M_ComputedNormals(benchmark::State& s) { loadAndFrame(s, false, false); }
void BM_LoadGlb1M_NormalMapTangents(benchmark::State& s) { loadAndFrame(s, true, true); }

} // namespace

BENCHMARK(BM_LoadGlb1M_FileNormals)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_LoadGlb1M_ComputedNormals)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_LoadGlb1M_NormalMapTangents)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

BENCHMARK_MAIN();
