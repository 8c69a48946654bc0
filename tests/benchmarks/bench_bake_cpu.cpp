// The CPU parts of a bake and of `lookbench bench`'s scenes, which the GPU timings do not show:
// the prefilter sample sets (built per mip on every bake), HDRI sanitising (per load), and the
// benchmark scenes' geometry (the 7x7 grid, the 1M-triangle height field). Run:
//   build/tests/bench_bake_cpu --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include "bench/bench_scenes.h"
#include "image/hdr_image.h"
#include "math/prefilter_samples.h"

#include <benchmark/benchmark.h>

using namespace lookbench;

namespace {

// All prefilter mips of the default bake (128 faces, 6 levels, 64 samples, 256 environment).
void prefilterSampleSets(benchmark::State& state)
{
    const unsigned samples = unsigned(state.range(0));
    for (auto _ : state)
        for (int m = 1; m < 6; ++m) {
            auto set = prefilterSamples(double(m) / 5.0, samples, 256, 5.0f, 1.0f);
            benchmark::DoNotOptimize(set.data());
        }
}
BENCHMARK(prefilterSampleSets)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);

// The 1024 x 512 sun sky with a bad value, as the loader sees a file.
void sanitiseHdri(benchmark::State& state)
{
    HdrImage base = bench::makeSunSky(1e5f);
    base.pixels[17] = glm::vec3(-1.0f);
    for (auto _ : state) {
        state.PauseTiming();
        HdrImage image = base;
        state.ResumeTiming();
        HdrLoadReport report;
        sanitiseImage(image, &report);
        benchmark::DoNotOptimize(report.negativeCount);
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(base.pixels.size() * sizeof(glm::vec3)));
}
BENCHMARK(sanitiseHdri)->Unit(benchmark::kMillisecond);

void sunSkyImage(benchmark::State& state)
{
    for (auto _ : state) {
        HdrImage image = bench::makeSunSky(1e5f);
        benchmark::DoNotOptimize(image.pixels.data());
    }
}
BENCHMARK(sunSkyImage)->Unit(benchmark::kMillisecond);

void sphereGridModel(benchmark::State& state)
{
    for (auto _ : state) {
        ModelData m = bench::makeSphereGridModel();
        benchmark::DoNotOptimize(m.primitives.data());
    }
}
BENCHMARK(sphereGridModel)->Unit(benchmark::kMillisecond);

void millionTriangleModel(benchmark::State& state)
{
    size_t triangles = 0;
    for (auto _ : state) {
        ModelData m = bench::makeHeightFieldModel(709);
        triangles = m.triangleCount();
        benchmark::DoNotOptimize(m.primitives.data());
    }
    state.counters["triangles"] = double(triangles);
}
BENCHMARK(millionTriangleModel)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
