#include "bench/bench_stats.h"

#include <algorithm>

namespace lookbench::bench {

Stats summarize(std::vector<double> values)
{
    Stats s;
    s.count = int(values.size());
    if (values.empty())
        return s;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    s.min = values.front();
    s.max = values.back();
    return s;
}

nlohmann::json toJson(const Stats& s)
{
    return {{"median", s.median}, {"min", s.min}, {"max", s.max}, {"runs", s.count}};
}

} // namespace lookbench::bench
