// Chapter 04: render pass, attachment load/store ops and layouts, framebuffers.
//
// Adds: the clear of chapter 03 done by a render pass instead of vkCmdClearColorImage. The render
// pass names the layouts, so the two hand-written barriers of chapter 03 disappear: the initial and
// final layouts and the subpass dependencies express them. One framebuffer per target image,
// rebuilt whenever the swapchain is.
// New common/ calls: vkt::createRenderPass, vkt::FramebufferSet (render_pass.hpp), vkt::OnExit (scope.hpp).
#include "app.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "scope.hpp"

namespace {

const vkt::ChapterInfo kChapter{
    .name = "04_render_pass",
    .summary = "Clears the window (or an offscreen image) through a render pass.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
};

void run(const vkt::Options& options) {
    vkt::RenderSetup setup = vkt::createRenderSetup(kChapter, options, {.requiredFeatures = {vkt::Feature::Synchronization2}});
    vkt::FrameLoop& loop = *setup.loop;
    const VkDevice device = setup.device.handle;

    //> objects
    // Each object is released by a guard written next to its creation; guards run in reverse
    // order when run() ends, normally or through an error.
    const VkRenderPass renderPass = vkt::createRenderPass(device, {.format = loop.format(), .finalLayout = loop.finalLayout()});
    const vkt::OnExit destroyPass([&] { vkDestroyRenderPass(device, renderPass, nullptr); });
    vkt::FramebufferSet framebuffers(device, renderPass); // one per target image, rebuilt with the swapchain
    const vkt::OnExit idle([&] { vkDeviceWaitIdle(device); }); // declared last, so it runs first
    //< objects

    vkt::runFrames(setup, options, [&](const vkt::Frame& frame, double seconds) {
        //> record
        const VkClearValue clear{.color = vkt::animatedClearColour(seconds)};
        loop.beginPass(frame, "render pass");
        vkt::beginRenderPass(frame.cmd, renderPass, framebuffers.get(loop, frame.imageIndex), frame.extent, {clear});
        vkCmdEndRenderPass(frame.cmd); // loadOp CLEAR did the work; storeOp STORE keeps it
        loop.endPass(frame);
        // The pass left the image in finalLayout, last touched by colour-attachment writes.
        return vkt::renderPassResult(loop.finalLayout());
        //< record
    });
    // Leaving run(): after the GPU is idle, the framebuffers, then the render pass; then the frame
    // loop, device, window and instance held by `setup`.
}

} // namespace

int main(int argc, char** argv) { return vkt::runChapter(argc, argv, kChapter, run); }
