#pragma once
// Summary of repeated timings: median and range. The median, not the mean, because a shared machine
// (llvmpipe on 2 cores used by a whole team) adds one-sided outliers that a mean would absorb.

#include <nlohmann/json.hpp>

#include <vector>

namespace lookbench::bench {

struct Stats {
    double median = 0.0;
    double min = 0.0;
    double max = 0.0;
    int count = 0;
};

// Median (mean of the middle two for an even count), min and max; all 0 for an empty list.
Stats summarize(std::vector<double> values);

// {"median": ..., "min": ..., "max": ..., "runs": n}
nlohmann::json toJson(const Stats& s);

} // namespace lookbench::bench
