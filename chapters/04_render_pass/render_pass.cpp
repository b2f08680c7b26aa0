#include "render_pass.hpp"

#include "check.hpp"
#include "frames.hpp"

#include <utility>

namespace vkt {

//> colour-pass
RenderPassDesc colourPass(VkFormat format, VkImageLayout finalLayout) {
    RenderPassDesc d;
    // CLEAR: the old contents are not loaded (cheaper than LOAD). UNDEFINED initial layout: we
    // don't care what was there. STORE: the result is kept and left in the layout that
    // presentation or the read-back expects.
    d.attachments.push_back({.sType = VK_STRUCTURE_TYPE_ATTACHMENT_DESCRIPTION_2,
                             .format = format,
                             .samples = VK_SAMPLE_COUNT_1_BIT,
                             .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                             .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                             .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                             .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                             .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                             .finalLayout = finalLayout});
    // In: the layout transition and our writes wait for (a) the acquire semaphore, waited on in
    // COLOR_ATTACHMENT_OUTPUT and ALL_TRANSFER (kAcquireWaitStages), (b) the previous frame's colour
    // writes to the same image (write-after-write) and (c) a previous read-back copy of it
    // (write-after-read).
    // A write-after-read needs only the execution dependency: no access of the copy to make visible.
    d.in = {.srcStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
            .dstStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            .srcAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
            .dstAccess = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
    // Out: a read-back copy after the pass sees the finished colour. Only a copy needs this one
    // (the test harness's read-back, or a chapter's own): presentation is ordered by the frame's
    // semaphore instead. A pass whose result a shader reads next names that read here instead.
    d.out = {.srcStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
             .dstStages = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
             .srcAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
             .dstAccess = VK_ACCESS_2_TRANSFER_READ_BIT};
    return d;
}
//< colour-pass

RenderPass createRenderPass(VkDevice device, const RenderPassDesc& d) {
    //> subpass
    const VkSubpassDescription2 subpass{
        .sType = VK_STRUCTURE_TYPE_SUBPASS_DESCRIPTION_2,
        .pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
        .colorAttachmentCount = 1,
        .pColorAttachments = &d.colour,
        .pResolveAttachments = d.resolve ? &*d.resolve : nullptr,
        .pDepthStencilAttachment = d.depth ? &*d.depth : nullptr,
    };
    //< subpass
    //> dependencies
    // Each dependency's scopes are a VkMemoryBarrier2 in its pNext: with one there, the
    // dependency's own (synchronization 1) stage and access masks are ignored.
    auto barrier = [](const PassDependency& p) {
        return VkMemoryBarrier2{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                .srcStageMask = p.srcStages,
                                .srcAccessMask = p.srcAccess,
                                .dstStageMask = p.dstStages,
                                .dstAccessMask = p.dstAccess};
    };
    const VkMemoryBarrier2 barriers[] = {barrier(d.in), barrier(d.out)};
    const VkSubpassDependency2 dependencies[] = {
        {.sType = VK_STRUCTURE_TYPE_SUBPASS_DEPENDENCY_2,
         .pNext = &barriers[0],
         .srcSubpass = VK_SUBPASS_EXTERNAL,
         .dstSubpass = 0},
        {.sType = VK_STRUCTURE_TYPE_SUBPASS_DEPENDENCY_2,
         .pNext = &barriers[1],
         .srcSubpass = 0,
         .dstSubpass = VK_SUBPASS_EXTERNAL},
    };
    const VkRenderPassCreateInfo2 info{
        .sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO_2,
        .attachmentCount = static_cast<uint32_t>(d.attachments.size()),
        .pAttachments = d.attachments.data(),
        .subpassCount = 1,
        .pSubpasses = &subpass,
        .dependencyCount = 2,
        .pDependencies = dependencies,
    };
    RenderPass pass(device);
    VK_CHECK(vkCreateRenderPass2(device, &info, nullptr, &pass.handle));
    //< dependencies
    return pass;
}

//> begin-render-pass-impl
void beginRenderPass(VkCommandBuffer cmd, VkRenderPass pass, VkFramebuffer framebuffer, VkExtent2D extent,
                     std::initializer_list<VkClearValue> clears) {
    const VkRenderPassBeginInfo begin{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                                      .renderPass = pass,
                                      .framebuffer = framebuffer,
                                      .renderArea = {{0, 0}, extent},
                                      .clearValueCount = static_cast<uint32_t>(clears.size()),
                                      .pClearValues = clears.begin()};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
}
//< begin-render-pass-impl

ImageState renderPassResult(VkImageLayout finalLayout) {
    return {finalLayout, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
}

FramebufferSet::FramebufferSet(VkDevice device, VkRenderPass pass, Resize resize, Attachments attachments)
    : device_(device), pass_(pass), resize_(std::move(resize)), attachments_(std::move(attachments)) {}

VkFramebuffer FramebufferSet::get(const FrameLoop& loop, uint32_t imageIndex) {
    if (recreations_ != loop.recreations()) {
        // The loop waited for the device before it recreated its images, and nothing was submitted
        // since: no frame in flight uses the old framebuffers, and no wait is needed here.
        framebuffers_.clear();
        const VkExtent2D extent = loop.extent();
        if (resize_) resize_(extent);
        for (uint32_t i = 0; i < loop.imageCount(); ++i) {
            const VkImageView target = loop.view(i);
            const std::vector<VkImageView> views =
                attachments_ ? attachments_(target) : std::vector<VkImageView>{target};
            //> framebuffer-info
            const VkFramebufferCreateInfo info{
                .sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                .renderPass = pass_,
                .attachmentCount = static_cast<uint32_t>(views.size()),
                .pAttachments = views.data(),
                .width = extent.width,
                .height = extent.height,
                .layers = 1,
            };
            VK_CHECK(vkCreateFramebuffer(device_, &info, nullptr, &framebuffers_.emplace_back(device_).handle));
            //< framebuffer-info
        }
        recreations_ = loop.recreations();
    }
    return framebuffers_.at(imageIndex);
}

} // namespace vkt
