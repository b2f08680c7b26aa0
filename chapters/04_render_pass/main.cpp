// Chapter 04: render pass, attachment load/store ops and layouts, framebuffers.
//
// Adds (render_pass.*): the clear of chapter 03 done by a render pass instead of
// vkCmdClearColorImage. The render pass names the layouts, so the two hand-written barriers of
// chapter 03 disappear: the initial and final layouts and the subpass dependencies express them.
// One framebuffer per target image, rebuilt whenever the swapchain is. --dynamic-rendering does
// the same with Vulkan 1.3's dynamic rendering (pass_target.*): no render pass, no framebuffers,
// and the layouts and dependencies of the same description recorded as barriers. Builds on
// chapters 01-03.
#include "app.hpp"
#include "pass_target.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "setup.hpp"

#include <optional>

namespace {

const vkt::ChapterInfo kChapter{
    .name = "04_render_pass",
    .summary = "Clears the window (or an offscreen image) through a render pass.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
    .extraFlags = {vkt::kDynamicRenderingFlag},
};

void run(const vkt::Options& options) {
    vkt::DeviceRequirements needs{.requiredFeatures = {vkt::Feature::Synchronization2}};
    const bool dynamic = vkt::useDynamicRendering(options, needs);
    vkt::RenderApp app(kChapter, options, needs);
    vkt::FrameLoop& loop = app.loop;
    const VkDevice device = app.device.handle;

    //> objects
    // Owners, declared after the frame loop, go before it: the loop has waited for the GPU by then.
    // Dynamic rendering needs neither a render pass nor framebuffers, only the description.
    const vkt::RenderPassDesc desc = vkt::colourPass(loop.format(), loop.finalLayout());
    vkt::RenderPass renderPass;
    std::optional<vkt::FramebufferSet> framebuffers; // one per target image, rebuilt with the swapchain
    std::optional<vkt::PassTarget> dynamicPass;
    if (dynamic) {
        dynamicPass.emplace(device, desc, true);
    } else {
        renderPass = vkt::createRenderPass(device, desc);
        framebuffers.emplace(device, renderPass);
    }
    //< objects

    while (const std::optional<vkt::Frame> frame = loop.begin()) {
        //> record
        const VkClearValue clear{.color = vkt::animatedClearColour(frame->seconds)};
        loop.beginPass(*frame, dynamic ? "dynamic rendering" : "render pass");
        if (dynamic) {
            dynamicPass->begin(loop, frame->cmd, frame->imageIndex, {frame->image, frame->view}, frame->extent,
                               {clear});
            dynamicPass->end(frame->cmd); // the clear is the load operation, as in the render pass
        } else {
            vkt::beginRenderPass(frame->cmd, renderPass, framebuffers->get(loop, frame->imageIndex), frame->extent,
                                 {clear});
            vkCmdEndRenderPass(frame->cmd); // loadOp CLEAR did the work; storeOp STORE keeps it
        }
        loop.endPass(*frame);
        // Either way the pass left the image in finalLayout, last touched by colour-attachment writes.
        loop.end(*frame, vkt::renderPassResult(loop.finalLayout()));
        //< record
    }
    app.finish();
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
