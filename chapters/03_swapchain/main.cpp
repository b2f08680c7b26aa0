// Chapter 03: window, surface, swapchain, frames in flight.
//
// Adds: a GLFW window and its surface, a swapchain (format, present mode, extent, image count)
// recreated when the window changes, two frames in flight, and a clear whose colour changes with
// time, through explicit synchronization2 layout transitions. Headless, offscreen images of the same
// format stand in for the swapchain and the last frame is read back.
// New common/ calls: vkt::createRenderSetup and vkt::runFrames (render_app.hpp), vkt::FrameLoop
// (frames.hpp), vkt::imageBarrier (gpu.hpp), vkt::parsePresentMode (swapchain.hpp),
// vkt::animatedClearColour (render_app.hpp).
#include "app.hpp"
#include "render_app.hpp"


namespace {

const vkt::ChapterInfo kChapter{
    .name = "03_swapchain",
    .summary = "Clears a window (or an offscreen image) to a colour that changes with time.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
    .extraFlags = {{"--present-mode", "fifo|mailbox|immediate", "how presented images reach the screen (default fifo)"}},
};


void run(const vkt::Options& options) {
    const VkPresentModeKHR presentMode = vkt::parsePresentMode(options.value("--present-mode", "fifo"));
    vkt::RenderSetup setup = vkt::createRenderSetup(
        kChapter, options, {.requiredFeatures = {vkt::Feature::Synchronization2}}, presentMode);
    vkt::FrameLoop& loop = *setup.loop;

    //> record
    vkt::runFrames(setup, options, [&](const vkt::Frame& frame, double seconds) {
        // UNDEFINED: the old contents are not needed. The source stages chain to the acquire wait.
        const vkt::ImageState undefined{VK_IMAGE_LAYOUT_UNDEFINED, vkt::kAcquireWaitStages, VK_ACCESS_2_NONE};
        const vkt::ImageState cleared{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                      VK_ACCESS_2_TRANSFER_WRITE_BIT};
        loop.beginPass(frame, "clear");
        vkt::imageBarrier(frame.cmd, frame.image, undefined, cleared);
        const VkClearColorValue colour = vkt::animatedClearColour(seconds);
        const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(frame.cmd, frame.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &all);
        vkt::imageBarrier(frame.cmd, frame.image, cleared, loop.finalState()); // to present, or to the read-back
        loop.endPass(frame);
        return loop.finalState();
    });
    //< record
}

} // namespace

int main(int argc, char** argv) { return vkt::runChapter(argc, argv, kChapter, run); }
