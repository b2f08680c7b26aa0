// The test harness as the frame loop meets it: what --timings, --output and --output-float need
// from each frame. The loop calls these at fixed points of a frame; none of them changes what the
// frame renders, and with none of those flags given they write nothing.
//
// This header is the lesson's side, and short. What is behind it (frame_harness.cpp, the pass
// timer, the timings file, the image files) is harness: safe to skip on a first read.
#pragma once

#include "barriers.hpp"
#include "image_io.hpp"
#include "options.hpp"
#include "sample_stats.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vkt {

class Device;
class PassTimer;

// The images frames render into, whoever made them: the swapchain's, or (headless) the harness's
// offscreen images. Everything after acquisition reads them from here, the same in both modes.
struct TargetImages {
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
};

struct HarnessConfig {
    uint64_t frames = 0;      // the run is over after this many frames (--frames); 0: when the window closes
    std::optional<double> dt; // animation time per frame (--dt); without it, the time since the first frame
    bool readback = false;    // keep the last frame's image (--output, --output-float)
    bool timestamps = false;  // GPU timestamps around passes (--timings, or a live display of them)
    uint64_t warmup = 0;      // the first frames, left out of the timings
};
// The harness's part of a run, from the command line: a headless run renders one frame unless
// --frames says more, a windowed one runs until its window is closed. A usage error (exit 2) for a
// --warmup that leaves no frame to time.
HarnessConfig harnessConfig(const Options& options, bool windowed);

class FrameHarness {
  public:
    FrameHarness(const Device& device, const HarnessConfig& config, uint32_t framesInFlight);
    FrameHarness(const FrameHarness&) = delete;
    FrameHarness& operator=(const FrameHarness&) = delete;
    ~FrameHarness();

    // Run control: whether no new frame may begin once `begun` frames have (the frame count is
    // reached, or SIGINT, SIGTERM or SIGHUP arrived), and the animation time of frame `frame`.
    bool runOver(uint64_t begun) const;
    // Headless, where there is no swapchain: `count` images that stand in for its images, each
    // with its own memory and view, owned by the harness until it goes. They are usable as colour
    // attachments, as the read-back's source and as whatever `extraUsage` adds.
    TargetImages offscreenImages(VkExtent2D extent, VkFormat format, VkImageUsageFlags extraUsage, uint32_t count);
    double animationSeconds(uint64_t frame);
    // Once a slot's fence has signalled, before frame `frame` reuses it: the slot's last
    // timestamps are read and the time since the previous frame began is counted.
    void slotFree(uint32_t slot, uint64_t frame);
    // Once the frame's command buffer has begun.
    void commandsBegun(uint32_t slot, VkCommandBuffer cmd, uint64_t frame);
    // Timestamps around a named pass (a string that outlives the loop, such as a literal).
    void beginPass(uint32_t slot, VkCommandBuffer cmd, const char* name);
    void endPass(uint32_t slot, VkCommandBuffer cmd);
    PassTimer& timer(uint32_t slot);
    // A pass timed elsewhere (another queue), counted unless its frame is a warm-up frame.
    void addPassTime(uint64_t frame, const char* name, double ms);
    // The medians of the last `n` frames' CPU time and pass times read back so far (empty unless
    // timestamps were asked for): what a live display shows.
    FrameTimings::Recent recentTimes(size_t n) const;
    // Last in a frame's command buffer, when the frame is to be read back: copies `image` (in
    // state `last`) to a host buffer, and leaves it in `last`'s layout again.
    void readBack(uint32_t slot, VkCommandBuffer cmd, VkImage image, VkExtent2D extent, const ImageState& last);

    // After the loop, with the GPU idle: writes what `options` asked for, all or nothing. That is
    // --output (the last frame read back, as sRGB RGBA8 from `format`), --output-float (the same,
    // decoded to linear, unless `more` holds a file of the chapter's own at that path), --timings
    // (of `frames` frames in `mode`, "headless" or "windowed", at `extent`), and the chapter's own
    // files `more`.
    void writeOutputs(const Options& options, VkFormat format, const char* mode, VkExtent2D extent, uint64_t frames,
                      std::vector<OutputFile> more);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace vkt
