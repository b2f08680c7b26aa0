// Chapter 03: what every rendering chapter sets up the same way (the instance with the window
// system's extensions, the window or headless mode, the device, the frame loop) and the outputs
// written after the loop: --output, --output-float and --timings.
#pragma once

#include "device.hpp"
#include "frames.hpp"
#include "instance.hpp"
#include "options.hpp"
#include "window.hpp"

#include <memory>

namespace vkt {

//> render-app
// Members are declared in creation order, so they are destroyed in reverse: loop, device, window
// (and its surface), instance. The loop refers to `device` and the window's surface to `instance`,
// so a RenderApp is neither copied nor moved: it is built in place, where it is used.
class RenderApp {
  public:
    // `targetUsage`: what the chapter does to a frame's image besides rendering to it and reading
    // it back (chapter 03 clears it with a transfer command: TRANSFER_DST).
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

    // After the frame loop: waits for the GPU, writes the outputs asked for and prints what ran.
    // `more` are a chapter's own files, written all or nothing with the others; one at the
    // --output-float path replaces the default, the 8-bit target decoded to linear.
    void finish(std::vector<OutputFile> more = {});
};
//< render-app

//> clear-colour
// The clear colour of chapters 03 and 04 at time `seconds`, linear RGB: three sines a third of a
// turn apart, so the colour cycles smoothly. The tests compute it independently.
VkClearColorValue animatedClearColour(double seconds);
//< clear-colour

} // namespace vkt
