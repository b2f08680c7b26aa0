// Chapter 03: the frame loop. Frames in flight, acquisition, submission, presentation, swapchain
// recreation, GPU timestamps and the read-back of the last frame — for a window and headless alike.
//
// Headless, a ring of offscreen images of the swapchain's format stands in for the swapchain:
// begin() hands out an image, end() submits; only "acquire" and "present" differ, so everything a
// chapter records after acquisition runs the same code in both modes.
#pragma once

#include "device.hpp"
#include "barriers.hpp"
#include "memory.hpp"
#include "image_io.hpp"
#include "swapchain.hpp"
#include "window.hpp"

#include <chrono>
#include <map>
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
};

// What a chapter records into for one frame.
struct Frame {
    uint64_t number = 0;     // 0, 1, 2, ...
    uint32_t slot = 0;       // which frame-in-flight resources (0..kFramesInFlight-1)
    uint32_t imageIndex = 0; // which target image
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkExtent2D extent{};
};

class FrameLoop {
public:
    explicit FrameLoop(const FrameLoopConfig& config);
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;
    ~FrameLoop();

    bool headless() const { return window_ == nullptr; }
    VkFormat format() const;
    VkExtent2D extent() const;
    uint32_t imageCount() const;
    VkImageView view(uint32_t image) const;
    std::vector<VkImageView> views() const;
    // The layout a frame's image must be in when end() is called: PRESENT_SRC_KHR for a swapchain,
    // TRANSFER_SRC_OPTIMAL for an offscreen image (ready to be read back).
    VkImageLayout finalLayout() const;
    // finalLayout() with the stage and access of what follows: the presentation engine, or a copy.
    ImageState finalState() const;
    // Changes whenever the target images were recreated: per-image objects (framebuffers) are stale.
    uint64_t generation() const { return generation_; }
    uint32_t recreations() const { return recreations_; }

    // Waits for the slot's previous frame, acquires an image (recreating the swapchain when it is
    // out of date, waiting while the window is minimized) and begins the command buffer.
    // Empty when the window was closed.
    std::optional<Frame> begin();
    // GPU timestamps around a named pass; their durations go into writeTimings().
    void beginPass(const Frame& frame, const std::string& name);
    void endPass(const Frame& frame);
    // `last` says how the chapter left the image (its layout must be finalLayout()). With `readback`
    // the image is also copied to a host buffer (see lastImage()). Submits and presents.
    void end(const Frame& frame, const ImageState& last, bool readback);

    // Waits for the GPU and returns the last read-back frame as sRGB RGBA8.
    Image8 lastImage();
    void writeTimings(const std::string& path);
    void waitIdle() const;

private:
    void createTarget();
    void destroyTarget();
    void recreate();
    void collectTimestamps(uint32_t slot);

    const Device& device_;
    Window* window_;
    FrameLoopConfig config_;

    Swapchain swapchain_;                   // windowed
    std::vector<Image> offscreen_;          // headless
    std::vector<VkSemaphore> renderDone_;   // one per target image: a present waits on its own
    VkCommandPool pool_ = VK_NULL_HANDLE;
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence inFlight = VK_NULL_HANDLE;
        VkSemaphore imageAvailable = VK_NULL_HANDLE;
        VkQueryPool queries = VK_NULL_HANDLE;
        std::vector<std::string> passes; // names of the passes timed in this slot's last frame
        bool pendingQueries = false;
        Buffer readback;
        VkExtent2D readbackExtent{};
        bool hasReadback = false;
        uint64_t frameNumber = 0;
    };
    std::vector<Slot> slots_;
    uint64_t frameCounter_ = 0;
    uint64_t generation_ = 0;
    uint32_t recreations_ = 0;
    bool needRecreate_ = false;
    std::optional<uint32_t> lastReadbackSlot_;

    bool timestampsSupported_ = false;
    std::map<std::string, std::vector<double>> gpuMs_;
    std::vector<double> cpuFrameMs_;
    std::optional<std::chrono::steady_clock::time_point> lastBegin_;
};

} // namespace vkt
