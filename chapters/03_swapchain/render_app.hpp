// Chapter 03: what every rendering chapter sets up the same way — the instance with the window
// system's extensions, the window or headless mode, the device, the frame loop — and the loop
// that runs frames and writes --output, --output-float and --timings.
#pragma once

#include "device.hpp"
#include "frames.hpp"
#include "instance.hpp"
#include "options.hpp"
#include "window.hpp"

#include <functional>
#include <memory>

namespace vkt {

// Members are declared in creation order, so they are destroyed in reverse: loop, device,
// window (and its surface), instance.
struct RenderSetup {
    Instance instance;
    std::unique_ptr<Window> window; // null when headless
    Device device;
    std::unique_ptr<FrameLoop> loop;
};

RenderSetup createRenderSetup(const ChapterInfo& chapter, const Options& options, DeviceRequirements requirements,
                              VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR);

//> clear-colour
// The clear colour of chapters 03 and 04 at time `seconds`, linear RGB: three sines a third of a
// turn apart, so the colour cycles smoothly. The tests compute it independently.
VkClearColorValue animatedClearColour(double seconds);
//< clear-colour

// Records one frame into frame.cmd at animation time `seconds`; returns how it left frame.image
// (which must be loop.finalState()).
using RecordFrame = std::function<ImageState(const Frame& frame, double seconds)>;

// Runs frames until --frames is reached or the window is closed (headless default: 1 frame), then
// writes the outputs that were asked for. Returns the number of frames rendered.
uint64_t runFrames(RenderSetup& setup, const Options& options, const RecordFrame& record);

} // namespace vkt
