// Chapter 03: the set-up every rendering chapter starts with, one step per call, in the order
// chapter 03's main makes them: the instance with the window system's extensions, the window (none
// headless), a device that can present to its surface, and the frame loop's configuration. The
// chapters after it get the same steps bundled, from render_app.hpp.
#pragma once

#include "device.hpp"
#include "frames.hpp"
#include "instance.hpp"
#include "options.hpp"
#include "window.hpp"

#include <memory>

namespace vkt {

// Headless, no surface extension is asked for: a machine without a display may offer none.
Instance createAppInstance(const ChapterInfo& chapter, const Options& options, bool headless);
// The window (--size, default 800x600) and its surface; nullptr when headless.
std::unique_ptr<Window> createAppWindow(const ChapterInfo& chapter, const Options& options, const Instance& instance,
                                        bool headless);
// With a window, the device must have a queue that presents to its surface, and the swapchain
// extension.
Device createAppDevice(const Instance& instance, const Window* window, DeviceRequirements requirements,
                       const Options& options);
// The frame loop's configuration: the present mode asked for if the surface offers it (else FIFO,
// with a note), the headless size, and the test harness's part of the command line. `usage`: what
// the chapter does to a frame's image besides rendering to it (chapter 03 clears it with a transfer
// command: TRANSFER_DST).
FrameLoopConfig appLoopConfig(const Options& options, const Device& device, Window* window, VkImageUsageFlags usage);
// Before the first frame: refuses outputs that would overwrite an input, and prints what runs where.
void announceRun(const ChapterInfo& chapter, const Options& options, const Device& device, const FrameLoop& loop);

//> clear-colour
// The clear colour of chapters 03 and 04 at time `seconds`, linear RGB: three sines a third of a
// turn apart, so the colour cycles smoothly. The tests compute it independently.
VkClearColorValue animatedClearColour(double seconds);
//< clear-colour

} // namespace vkt
