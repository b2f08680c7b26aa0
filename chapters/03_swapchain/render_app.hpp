// support: safe to skip on a first read. Chapter 03's set-up (setup.hpp), which its main makes one
// step at a time, bundled in one object for the chapters after it, with the outputs written
// after the loop (--output, --output-float, --timings).
#pragma once

#include "setup.hpp"

namespace vkt {

//> render-app
// Members are declared in creation order, so they are destroyed in reverse: loop, device, window
// (and its surface), instance. The loop refers to `device` and the window's surface to `instance`,
// so a RenderApp is neither copied nor moved: it is built in place, where it is used.
class RenderApp {
  public:
    // `targetUsage`: as appLoopConfig's `usage`.
    RenderApp(const ChapterInfo& chapter, const Options& options, DeviceRequirements requirements,
              VkImageUsageFlags targetUsage = 0);
    RenderApp(const RenderApp&) = delete;
    RenderApp& operator=(const RenderApp&) = delete;
    RenderApp(RenderApp&&) = delete;
    RenderApp& operator=(RenderApp&&) = delete;

    const Options options;
    const bool headless; // --headless, or no display to open a window on
    Instance instance;
    std::unique_ptr<Window> window; // null when headless
    Device device;
    FrameLoop loop;

    // After the frame loop: as FrameLoop::writeOutputs.
    void finish(std::vector<OutputFile> more = {}) { loop.writeOutputs(options, std::move(more)); }
};
//< render-app

} // namespace vkt
