// Per-frame measurements and how the timings file reports them: a bounded window of samples, its
// median, 5th and 95th percentiles, and the file of CPU frame times and GPU pass times.
//
// Support, not a Vulkan lesson: chapter 03's frame loop calls it for --timings.
//
// harness: safe to skip on a first read.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vkt {

// The last `capacity` samples of a per-frame measurement: a long windowed run keeps a window of
// them instead of growing without bound.
class SampleWindow {
  public:
    static constexpr size_t capacity = 4096;
    void add(double value);
    const std::vector<double>& values() const { return values_; }
    // The newest `n` samples (all of them when there are fewer).
    std::vector<double> last(size_t n) const;

  private:
    std::vector<double> values_;
    size_t next_ = 0;
};

// The nearest-rank percentile p (in [0, 1]) of `v`, 0 when it is empty.
double percentile(std::vector<double> v, double p);

// {"median": ..., "p5": ..., "p95": ..., "samples": n} of the window.
std::string statsJson(const SampleWindow& w);

// What --timings collects: how long each frame took on the CPU, and each named pass on the GPU.
class FrameTimings {
  public:
    void addCpuFrame(double ms) { cpu_.add(ms); }
    void addGpuPass(std::string_view pass, double ms);
    // The timings file: `fields` first (each a name and a value already in JSON), then
    // "cpu_frame_ms" and "gpu_ms" (one entry per pass), each as statsJson.
    std::string json(const std::vector<std::pair<std::string, std::string>>& fields) const;
    // The medians of the newest `n` samples, for a live display: the CPU frame time, and each
    // pass by name.
    struct Recent {
        double cpuMs = 0;
        std::vector<std::pair<std::string, double>> gpuMs;
    };
    Recent recent(size_t n) const;

  private:
    SampleWindow cpu_;
    std::map<std::string, SampleWindow, std::less<>> gpu_;
};

// `s` as a JSON string: quotes and backslashes escaped, control characters left out.
std::string jsonString(const std::string& s);

} // namespace vkt
