// harness: safe to skip on a first read. What --timings, --output and --output-float need from
// each frame (frame_harness.hpp).
#include "frame_harness.hpp"

#include "app.hpp"
#include "device.hpp"
#include "error.hpp"
#include "memory.hpp"
#include "outputs.hpp"
#include "pass_timer.hpp"
#include "readback.hpp"
#include "sample_stats.hpp"
#include "untrusted.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

namespace vkt {

namespace {
constexpr uint32_t kMaxPasses = 8; // timed passes per frame
} // namespace

struct FrameHarness::State {
    const Device& device;
    HarnessConfig config;
    struct Slot {
        PassTimer timer; // the passes of this slot's last frame, read back after its fence
        Buffer readback;
        VkExtent2D readbackExtent{};
    };
    std::vector<Slot> slots;
    std::optional<uint32_t> lastReadbackSlot;
    FrameTimings timings;
    std::optional<std::chrono::steady_clock::time_point> lastBegin, start;
    std::vector<Image> offscreen; // headless: the images that stand in for a swapchain's

    void addPassTime(uint64_t frame, const char* name, double ms) {
        if (frame >= config.warmup) timings.addGpuPass(name, ms); // warm-up frames are read, not counted
    }
    Image8 lastImage(VkFormat format) const; // the last frame read back, as sRGB RGBA8
    std::string timingsJson(const char* mode, VkExtent2D extent, uint64_t frames);
    void collect(uint32_t slot) {
        slots[slot].timer.collect([&](uint64_t frame, const char* name, double ms) { addPassTime(frame, name, ms); });
    }
};

FrameHarness::FrameHarness(const Device& device, const HarnessConfig& config, uint32_t framesInFlight)
    : state_(std::make_unique<State>(State{.device = device, .config = config})) {
    state_->slots.resize(framesInFlight);
    // Timestamps only when asked for, and where the queue family writes them.
    if (config.timestamps && PassTimer::available(device, device.families.graphics))
        for (State::Slot& slot : state_->slots) slot.timer = PassTimer(device, device.families.graphics, kMaxPasses);
}

FrameHarness::~FrameHarness() = default;

bool FrameHarness::runOver(uint64_t begun) const {
    return (state_->config.frames != 0 && begun >= state_->config.frames) || stopRequested();
}

TargetImages FrameHarness::offscreenImages(VkExtent2D extent, VkFormat format, VkImageUsageFlags extraUsage,
                                           uint32_t count) {
    // TRANSFER_SRC so that an image can be read back (--output, --output-float).
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | extraUsage;
    TargetImages target{.format = format, .extent = extent};
    for (uint32_t i = 0; i < count; ++i) {
        state_->offscreen.push_back(createImage2D(state_->device, extent, format, usage));
        target.images.push_back(state_->offscreen.back().handle);
        target.views.push_back(state_->offscreen.back().view);
    }
    return target;
}

double FrameHarness::animationSeconds(uint64_t frame) {
    State& s = *state_;
    const auto now = std::chrono::steady_clock::now();
    if (!s.start) s.start = now;
    return s.config.dt ? static_cast<double>(frame) * *s.config.dt
                       : std::chrono::duration<double>(now - *s.start).count();
}

void FrameHarness::slotFree(uint32_t slot, uint64_t frame) {
    noteLoopEvent(LoopEvent::FrameBegun); // past the loop's last check: run control's count of frames begun
    State& s = *state_;
    s.collect(slot); // this slot's, just waited for
    const auto now = std::chrono::steady_clock::now();
    if (s.lastBegin && frame > s.config.warmup) // the time since the previous frame began
        s.timings.addCpuFrame(std::chrono::duration<double, std::milli>(now - *s.lastBegin).count());
    s.lastBegin = now;
}

void FrameHarness::commandsBegun(uint32_t slot, VkCommandBuffer cmd, uint64_t frame) {
    state_->slots[slot].timer.reset(cmd, frame);
}

void FrameHarness::beginPass(uint32_t slot, VkCommandBuffer cmd, const char* name) {
    state_->slots[slot].timer.begin(cmd, name);
}

void FrameHarness::endPass(uint32_t slot, VkCommandBuffer cmd) {
    state_->slots[slot].timer.end(cmd);
}

FrameTimings::Recent FrameHarness::recentTimes(size_t n) const {
    return state_->timings.recent(n);
}

PassTimer& FrameHarness::timer(uint32_t slot) {
    return state_->slots[slot].timer;
}

void FrameHarness::addPassTime(uint64_t frame, const char* name, double ms) {
    state_->addPassTime(frame, name, ms);
}

void recordReadback(const Device& device, VkCommandBuffer cmd, VkImage image, const ImageState& from, VkExtent2D extent,
                    VkDeviceSize texelBytes, Buffer& buffer) {
    const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * texelBytes;
    if (buffer.size < bytes)
        buffer = createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    imageBarrier(cmd, image, from,
                 {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    copyImageToBuffer(cmd, image, extent, buffer.handle);
    copyToHostBarrier(cmd); // the host reads the buffer after the fence
}

void FrameHarness::readBack(uint32_t slot, VkCommandBuffer cmd, VkImage image, VkExtent2D extent,
                            const ImageState& last) {
    State& s = *state_;
    recordReadback(s.device, cmd, image, last, extent, 4, s.slots[slot].readback);
    if (last.layout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL) // back to PRESENT_SRC for the presentation engine
        imageBarrier(cmd, image, {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE},
                     {last.layout, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, VK_ACCESS_2_NONE});
    s.slots[slot].readbackExtent = extent;
    s.lastReadbackSlot = slot;
}

Image8 FrameHarness::State::lastImage(VkFormat format) const {
    if (!lastReadbackSlot) throw Error("no frame was read back");
    const Slot& slot = slots[*lastReadbackSlot];
    slot.readback.invalidate();
    Image8 img{slot.readbackExtent.width, slot.readbackExtent.height, {}};
    const auto* src = static_cast<const uint8_t*>(slot.readback.mapped);
    img.rgba.assign(src, src + size_t(img.width) * img.height * 4);
    if (format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM)
        for (size_t i = 0; i < img.rgba.size(); i += 4) std::swap(img.rgba[i], img.rgba[i + 2]);
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255; // the window shows opaque colour
    return img;
}

std::string FrameHarness::State::timingsJson(const char* mode, VkExtent2D extent, uint64_t frames) {
    for (uint32_t slot = 0; slot < slots.size(); ++slot) collect(slot);
    char period[32];
    std::snprintf(period, sizeof period, "%g", double(device.info.limits.timestampPeriod));
    return timings.json({{"device", jsonString(device.info.name)},
                         {"driver", jsonString(device.info.driverName + " " + device.info.driverInfo)},
                         {"mode", jsonString(mode)},
                         {"size", "[" + std::to_string(extent.width) + ", " + std::to_string(extent.height) + "]"},
                         {"frames", std::to_string(frames)},
                         {"warmup_frames", std::to_string(config.warmup)},
                         {"timestamp_period_ns", period}});
}

void FrameHarness::writeOutputs(const Options& options, VkFormat format, const char* mode, VkExtent2D extent,
                                uint64_t frames, std::vector<OutputFile> more) {
    // What was asked for is the configuration's (harnessConfig): the frames were read back and timed for it.
    std::optional<Image8> lastFrame;
    if (frames > 0 && state_->config.readback) lastFrame = state_->lastImage(format);
    std::optional<std::string> timings;
    if (state_->config.timestamps && !options.timings.empty()) timings = state_->timingsJson(mode, extent, frames);
    // Every output is encoded first and written all or nothing: a failure leaves none of them.
    std::vector<OutputFile> files = std::move(more);
    if (lastFrame) {
        if (!options.output.empty()) files.push_back({options.output, encodePng(*lastFrame)});
        // The 8-bit sRGB target decoded to linear, unless the chapter has an image of its own.
        const bool own =
            std::any_of(files.begin(), files.end(), [&](const OutputFile& f) { return f.path == options.outputFloat; });
        if (!options.outputFloat.empty() && !own)
            files.push_back(
                {options.outputFloat, encodePfm(lastFrame->width, lastFrame->height, decodeToLinear(*lastFrame))});
    }
    if (timings) files.push_back({options.timings, {timings->begin(), timings->end()}});
    writeFiles(files);
    for (const OutputFile& f : files) std::printf("wrote %s\n", printable(f.path, 300).c_str());
}

} // namespace vkt
