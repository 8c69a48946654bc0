#include "image/box_downsample.h"

#include <algorithm>
#include <thread>

namespace lookbench {
namespace {

// First source index of output cell `i` when `from` pixels fall into `to` cells.
int cellStart(int i, int from, int to) { return int((long long)i * from / to); }

void reduceRows(const HdrImage& in, HdrImage& out, int yBegin, int yEnd)
{
    std::vector<glm::vec3> rowSum(size_t(out.width));
    for (int y = yBegin; y < yEnd; ++y) {
        const int y0 = cellStart(y, in.height, out.height), y1 = cellStart(y + 1, in.height, out.height);
        std::fill(rowSum.begin(), rowSum.end(), glm::vec3(0.0f));
        for (int sy = y0; sy < y1; ++sy) {
            const glm::vec3* src = &in.pixels[size_t(sy) * size_t(in.width)];
            for (int x = 0; x < out.width; ++x) {
                const int x0 = cellStart(x, in.width, out.width), x1 = cellStart(x + 1, in.width, out.width);
                glm::vec3 s(0.0f);
                for (int sx = x0; sx < x1; ++sx)
                    s += src[sx];
                rowSum[size_t(x)] += s;
            }
        }
        for (int x = 0; x < out.width; ++x) {
            const int cols = cellStart(x + 1, in.width, out.width) - cellStart(x, in.width, out.width);
            out.at(x, y) = rowSum[size_t(x)] / float(cols * (y1 - y0));
        }
    }
}

} // namespace

HdrImage boxDownsample(const HdrImage& image, int levels)
{
    if (levels <= 0 || image.pixels.empty())
        return image;
    HdrImage out;
    out.width = std::max(1, image.width >> levels);
    out.height = std::max(1, image.height >> levels);
    out.pixels.resize(size_t(out.width) * size_t(out.height));
    // The work is a memory sweep over the whole source; two threads keep both cores of a small machine
    // busy, and rows are independent.
    const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, std::min(8, out.height));
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t)
        workers.emplace_back(reduceRows, std::cref(image), std::ref(out), out.height * t / threads,
                             out.height * (t + 1) / threads);
    reduceRows(image, out, 0, out.height / threads);
    for (auto& w : workers)
        w.join();
    return out;
}

} // namespace lookbench
