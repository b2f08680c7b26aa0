// harness: safe to skip on a first read. The harness as no-ops, for the lesson-only build
// (VKT_LESSON_ONLY): a chapter runs in its window until the window is closed or a signal arrives,
// its animation follows the clock, and nothing is timed, read back or written. What needs the
// harness (a headless run, --output, --output-float, --timings) is refused with an error.
#include "frame_harness.hpp"

#include "app.hpp"
#include "error.hpp"
#include "pass_timer.hpp"

#include <chrono>

namespace vkt {

namespace {
Error needsHarness(const char* what) {
    return Error(std::string(what) + ": the test harness does that, and this build has none (VKT_LESSON_ONLY)");
}
} // namespace

struct FrameHarness::State {
    PassTimer none; // records nothing: it was never created for a queue
    std::optional<std::chrono::steady_clock::time_point> start;
};

FrameHarness::FrameHarness(const Device&, const HarnessConfig& config, uint32_t) : state_(std::make_unique<State>()) {
    // Refused before the first frame, not after a run the user had to close: what only the
    // harness does. A headless run asks for one frame unless told otherwise (harness_config.cpp).
    if (config.readback || config.timestamps) throw needsHarness("--output, --output-float and --timings");
    if (config.dt || config.warmup != 0) throw needsHarness("--dt and --warmup");
    if (config.frames != 0) throw needsHarness("a headless run (no display, or --headless), or --frames");
}
FrameHarness::~FrameHarness() = default;

bool FrameHarness::runOver(uint64_t) const {
    return stopRequested(); // no frame count: the window, or a signal, ends the run
}

double FrameHarness::animationSeconds(uint64_t) {
    const auto now = std::chrono::steady_clock::now();
    if (!state_->start) state_->start = now;
    return std::chrono::duration<double>(now - *state_->start).count();
}

void FrameHarness::slotFree(uint32_t, uint64_t) {
    noteLoopEvent(LoopEvent::FrameBegun); // run control stays: what a stop signal interrupted
}
void FrameHarness::commandsBegun(uint32_t, VkCommandBuffer, uint64_t) {}
void FrameHarness::beginPass(uint32_t, VkCommandBuffer, const char*) {}
void FrameHarness::endPass(uint32_t, VkCommandBuffer) {}
PassTimer& FrameHarness::timer(uint32_t) {
    return state_->none;
}
void FrameHarness::addPassTime(uint64_t, const char*, double) {}

FrameTimings::Recent FrameHarness::recentTimes(size_t) const {
    return {};
}
void FrameHarness::readBack(uint32_t, VkCommandBuffer, VkImage, VkExtent2D, const ImageState&) {}

// --output, --output-float and --timings were refused when the harness was made.
void FrameHarness::writeOutputs(const Options&, VkFormat, const char*, VkExtent2D, uint64_t,
                                std::vector<OutputFile> more) {
    if (!more.empty()) throw needsHarness("a chapter's own output files");
}

TargetImages FrameHarness::offscreenImages(VkExtent2D, VkFormat, VkImageUsageFlags, uint32_t) {
    throw needsHarness("a headless run (no display, or --headless)");
}

} // namespace vkt
