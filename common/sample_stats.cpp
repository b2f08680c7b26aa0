// harness: safe to skip on a first read. The timings file: samples, percentiles, JSON (sample_stats.hpp).
#include "sample_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace vkt {

void SampleWindow::add(double value) {
    if (values_.size() < capacity)
        values_.push_back(value);
    else
        values_[next_++ % capacity] = value; // overwrite the oldest
}

std::vector<double> SampleWindow::last(size_t n) const {
    n = std::min(n, values_.size());
    std::vector<double> newest;
    newest.reserve(n);
    // Before the window is full the newest are at the end; after, just before next_ (mod capacity).
    const size_t end = values_.size() < capacity ? values_.size() : next_ % capacity + capacity;
    for (size_t i = end - n; i < end; ++i) newest.push_back(values_[i % values_.size()]);
    return newest;
}

FrameTimings::Recent FrameTimings::recent(size_t n) const {
    Recent r{.cpuMs = percentile(cpu_.last(n), 0.5), .gpuMs = {}};
    for (const auto& [name, window] : gpu_) r.gpuMs.emplace_back(name, percentile(window.last(n), 0.5));
    return r;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t rank = static_cast<size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

std::string statsJson(const SampleWindow& w) {
    const std::vector<double>& v = w.values();
    char buf[200];
    std::snprintf(buf, sizeof buf, "{\"median\": %.6f, \"p5\": %.6f, \"p95\": %.6f, \"samples\": %zu}",
                  percentile(v, 0.5), percentile(v, 0.05), percentile(v, 0.95), v.size());
    return buf;
}

void FrameTimings::addGpuPass(std::string_view pass, double ms) {
    auto it = gpu_.find(pass);
    if (it == gpu_.end()) it = gpu_.emplace(std::string(pass), SampleWindow{}).first;
    it->second.add(ms);
}

std::string FrameTimings::json(const std::vector<std::pair<std::string, std::string>>& fields) const {
    std::ostringstream out;
    out << "{\n";
    for (const auto& [name, value] : fields) out << "  " << jsonString(name) << ": " << value << ",\n";
    out << "  \"cpu_frame_ms\": " << statsJson(cpu_) << ",\n";
    out << "  \"gpu_ms\": {";
    bool first = true;
    for (const auto& [name, samples] : gpu_) {
        out << (first ? "\n" : ",\n") << "    " << jsonString(name) << ": " << statsJson(samples);
        first = false;
    }
    out << (first ? "" : "\n  ") << "}\n}\n";
    return out.str();
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    return out + "\"";
}

} // namespace vkt
