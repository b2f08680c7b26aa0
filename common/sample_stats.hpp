// Per-frame measurements and how the timings file reports them: a bounded window of samples, and
// its median, 5th and 95th percentiles as JSON.
//
// Support, not a Vulkan lesson: chapter 03's frame loop calls it for --timings.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vkt {

// The last `capacity` samples of a per-frame measurement: a long windowed run keeps a window of
// them instead of growing without bound.
class SampleWindow {
  public:
    static constexpr size_t capacity = 4096;
    void add(double value);
    const std::vector<double>& values() const { return values_; }

  private:
    std::vector<double> values_;
    size_t next_ = 0;
};

// The nearest-rank percentile p (in [0, 1]) of `v`, 0 when it is empty.
double percentile(std::vector<double> v, double p);

// {"median": ..., "p5": ..., "p95": ..., "samples": n} of the window.
std::string statsJson(const SampleWindow& w);

// `s` as a JSON string: quotes and backslashes escaped, control characters left out.
std::string jsonString(const std::string& s);

} // namespace vkt
