// harness: safe to skip on a first read. What the command line asks of the harness (frame_harness.hpp),
// the same in the full build and the lesson-only one, which refuses what it cannot do.
#include "frame_harness.hpp"

#include "error.hpp"

#include <string>

namespace vkt {

HarnessConfig harnessConfig(const Options& options, bool windowed) {
    if (!windowed && !options.frames && options.warmup > 0) // headless renders one frame: nothing left to time
        throw UsageError("--warmup " + std::to_string(options.warmup) +
                         " leaves no frame to time: a headless run renders 1 frame unless --frames says more");
    return {.frames = options.frames.value_or(windowed ? 0 : 1),
            .dt = options.dt,
            .readback = !options.output.empty() || !options.outputFloat.empty(),
            .timestamps = !options.timings.empty() || options.liveTimings,
            .warmup = options.warmup};
}

} // namespace vkt
