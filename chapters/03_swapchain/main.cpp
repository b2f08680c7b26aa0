// Chapter 03: window, surface, swapchain, frames in flight.
//
// Adds: a window's surface (window.*; the GLFW window is support), a swapchain whose format, present mode, extent
// and image count are chosen from what the surface supports (swapchain.*), and the frame loop
// (frames.*): two frames in flight, acquire, submit, present, recreation when the window changes,
// and offscreen images that stand in for the swapchain when there is no display. Image views and
// the synchronization2 barriers the clear needs are taught here too (swapchain.*, barriers.*).
// main makes the set-up one step at a time (setup.*); every later chapter repeats it, bundled
// (render_app.*). Builds on chapters 01-02.
#include "app.hpp"
#include "setup.hpp"

namespace {

const vkt::ChapterInfo kChapter{
    .name = "03_swapchain",
    .summary = "Clears a window (or an offscreen image) to a colour that changes with time.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
};

void run(const vkt::Options& options) {
    //> setup
    // The instance (with a window, the surface extensions GLFW names), the window and its surface,
    // a device that can present to it, and the loop over its swapchain; members of one object in
    // the chapters after this one (render_app.hpp). Destroyed in reverse order, when run returns.
    const bool headless = vkt::useHeadless(options); // --headless, or no display to open a window on
    const vkt::Instance instance = vkt::createAppInstance(kChapter, options, headless);
    const std::unique_ptr<vkt::Window> window = vkt::createAppWindow(kChapter, options, instance, headless);
    const vkt::Device device =
        vkt::createAppDevice(instance, window.get(), {.requiredFeatures = {vkt::Feature::Synchronization2}}, options);
    // The frame's image is cleared with a transfer command, so it needs TRANSFER_DST usage.
    vkt::FrameLoop loop(vkt::appLoopConfig(options, device, window.get(), VK_IMAGE_USAGE_TRANSFER_DST_BIT));
    vkt::announceRun(kChapter, options, device, loop);
    //< setup

    //> loop
    // begin(): wait for this slot's previous frame, acquire an image, begin the command buffer.
    // It returns nothing once the loop is over (window closed, --frames reached, a signal).
    while (const std::optional<vkt::Frame> frame = loop.begin()) {
        // UNDEFINED: the old contents are not needed. The source stages chain to the acquire wait.
        const vkt::ImageState undefined{VK_IMAGE_LAYOUT_UNDEFINED, vkt::kAcquireWaitStages, VK_ACCESS_2_NONE};
        const vkt::ImageState cleared{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                      VK_ACCESS_2_TRANSFER_WRITE_BIT};
        loop.beginPass(*frame, "clear");
        vkt::imageBarrier(frame->cmd, frame->image, undefined, cleared);
        const VkClearColorValue colour = vkt::animatedClearColour(frame->seconds);
        const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(frame->cmd, frame->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &all);
        vkt::imageBarrier(frame->cmd, frame->image, cleared, loop.finalState()); // to present, or to the read-back
        loop.endPass(*frame);
        // end(): end the command buffer, submit it, present (or, headless, keep the image).
        loop.end(*frame, loop.finalState());
    }
    loop.writeOutputs(options); // --output, --output-float, --timings
    //< loop
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
