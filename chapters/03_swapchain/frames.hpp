// Chapter 03: the frame loop. Frames in flight, acquisition, submission, presentation and swapchain
// recreation, for a window and headless alike. What --timings and --output need from a frame (GPU
// timestamps, the read-back) is the test harness's, reached through frame_harness.hpp.
//
// Headless, a ring of offscreen images of the swapchain's format stands in for the swapchain:
// begin() hands out an image, end() submits; only "acquire" and "present" differ, so everything a
// chapter records after acquisition runs the same code in both modes.
#pragma once

#include "barriers.hpp"
#include "device.hpp"
#include "frame_harness.hpp"
#include "owner.hpp"
#include "swapchain.hpp"
#include "window.hpp"

#include <optional>
#include <string>
#include <vector>

namespace vkt {

inline constexpr uint32_t kFramesInFlight = 2;

//> acquire-stage
// The stages that wait for the acquire semaphore: the first writes to a frame's image happen in
// one of them (a clear or copy in TRANSFER, a render pass in COLOR_ATTACHMENT_OUTPUT). A chapter's
// first barrier on the image must use these as its source stages, so it chains to the wait.
inline constexpr VkPipelineStageFlags2 kAcquireWaitStages =
    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
//< acquire-stage

struct FrameLoopConfig {
    const Device* device = nullptr;
    Window* window = nullptr; // nullptr: headless
    Extent2D size{800, 600};  // headless image size (a window has its own)
    VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
    VkFormat headlessFormat = VK_FORMAT_B8G8R8A8_SRGB;
    HarnessConfig harness;            // --frames, --dt, --output, --timings, --warmup: the test harness's
    VkImageUsageFlags extraUsage = 0; // what the chapter does to a frame's image besides rendering to it
};

// What a chapter records into for one frame.
struct Frame {
    uint64_t number = 0;     // 0, 1, 2, ...
    double seconds = 0;      // animation time: number * dt, or the time since the first frame
    uint32_t slot = 0;       // which frame-in-flight resources (0..kFramesInFlight-1)
    uint32_t imageIndex = 0; // which target image
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkExtent2D extent{};
    bool readBack = false; // end() has the harness copy this frame's image: a chapter with
                           // images of its own to read back copies them in the same frames
};

// Semaphores a frame's submission waits on and signals besides the loop's own: the frame loop
// builds its acquire and present semaphores this way, and a chapter adds work on another queue.
struct FrameSemaphores {
    std::vector<VkSemaphoreSubmitInfo> wait, signal;
};

class FrameLoop {
  public:
    explicit FrameLoop(const FrameLoopConfig& config);
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;
    ~FrameLoop();

    bool headless() const { return window_ == nullptr; }
    VkFormat format() const { return target_.format; }
    VkExtent2D extent() const { return target_.extent; }
    uint32_t imageCount() const { return static_cast<uint32_t>(target_.images.size()); }
    VkImageView view(uint32_t image) const { return target_.views[image]; }
    // The layout a frame's image must be in when end() is called: PRESENT_SRC_KHR for a swapchain,
    // TRANSFER_SRC_OPTIMAL for an offscreen image (ready to be read back).
    VkImageLayout finalLayout() const { return finalState().layout; }
    // finalLayout() with the stage and access of what follows: the presentation engine, or a copy.
    ImageState finalState() const;
    // How often the target images were recreated: per-image objects made before the last
    // recreation (framebuffers) are stale.
    uint32_t recreations() const { return recreations_; }
    VkPresentModeKHR presentMode() const { return config_.presentMode; }

    // Waits for the slot's previous frame, acquires an image (recreating the swapchain when it is
    // out of date, waiting while the window is minimized) and begins the command buffer. Empty
    // when the loop is over (the window was closed, the frame count reached or a signal arrived,
    // checked again after the wait); then the GPU is idle, so whatever the frames used can be
    // destroyed. A signal before the first frame throws StopRequested: there is nothing to write.
    std::optional<Frame> begin();
    // GPU timestamps around a named pass, for --timings (the harness's; nothing is recorded
    // unless config.timestamps).
    void beginPass(const Frame& frame, const char* name) { harness_.beginPass(frame.slot, frame.cmd, name); }
    void endPass(const Frame& frame) { harness_.endPass(frame.slot, frame.cmd); }
    // The test harness's side of the loop: the timings and the frame read back, after the loop.
    FrameHarness& harness() { return harness_; }
    // `last` says how the chapter left the image (its layout must be finalLayout()). The image is
    // copied to a host buffer when config.readback asks for it (every frame, since a window's close
    // or a signal can make any frame the last). Submits and presents.
    void end(const Frame& frame, const ImageState& last, const FrameSemaphores& semaphores = {});

    void waitIdle() const;
    // After the loop: waits for the GPU, has the test harness write the outputs the run asked for
    // (`more`: a chapter's own files, written all or nothing with the others; one at the
    // --output-float path replaces the default, the 8-bit target decoded to linear) and prints
    // what ran.
    void writeOutputs(const Options& options, std::vector<OutputFile> more = {});

  private:
    void createTarget();
    void destroyTarget();
    void recreate();
    std::optional<Frame> finish(); // the loop is over

    const Device& device_;
    Window* window_;
    FrameLoopConfig config_;

    Swapchain swapchain_; // windowed
    TargetImages target_; // its images, or the harness's (headless), which everything after acquisition uses
    std::vector<Semaphore> renderDone_; // one per target image: a present waits on its own
    CommandPool pool_;
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        Fence inFlight;
        Semaphore imageAvailable;
    };
    std::vector<Slot> slots_;
    uint64_t frameCounter_ = 0;
    uint32_t recreations_ = 0;
    bool needRecreate_ = false;
    bool finished_ = false;

    FrameHarness harness_;
};

} // namespace vkt
