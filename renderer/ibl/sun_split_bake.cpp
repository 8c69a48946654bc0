// The sun split of the bake (issue 22, BakeSettings::splitSun; docs/hdri-sun.md): the passes bake the
// HDRI without its sun, the maps keep the whole HDRI's cube for the sky and the reference.
#include "ibl/ibl_baker.h"

#include "math/sun_detection.h"
#include "math/sun_split.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace lookbench {

const HdrImage& IblBaker::sunSplitSource(const HdrImage& image, EnvironmentMaps& maps, HdrImage* sunless,
                                         PassReport& report)
{
    const auto start = std::chrono::steady_clock::now();
    const SunDetection detection = detectSun(image);
    maps.sunDescription = describeSun(detection);
    report.name = "sun_split";
    report.resolution = std::to_string(image.width) + "x" + std::to_string(image.height);
    report.samples = 1;
    if (detection.sun.present) {
        *sunless = removeSun(image, detection);
        maps.sun = detection.sun;
    }
    report.gpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return detection.sun.present ? *sunless : image;
}

void IblBaker::finishSunSplit(const HdrImage& image, const BakeSettings& s, EnvironmentMaps& maps, PassReport& report)
{
    gl::FencedPassTimer timer;
    timer.begin();
    maps.bakeSource = std::move(maps.environment);
    maps.bakeSourceSize = maps.environmentSize;
    environmentPass(image, s, maps);
    timer.end();
    report.gpuMs += timer.wallMilliseconds();
    report.timerQueryMs = timer.queryMilliseconds();
}

} // namespace lookbench
