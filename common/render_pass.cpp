#include "render_pass.hpp"

#include "error.hpp"

namespace vkt {

//> create-render-pass
VkRenderPass createRenderPass(VkDevice device, const RenderPassConfig& c) {
    const bool msaa = c.samples != VK_SAMPLE_COUNT_1_BIT;
    // Attachment 0 is drawn into. CLEAR: its old contents are not loaded (cheaper than LOAD).
    // UNDEFINED initial layout: we don't care what was there. Without MSAA it is the target itself,
    // stored and left in the layout that presentation or the read-back expects. With MSAA it is a
    // multisampled image whose samples are discarded after being resolved into attachment 1.
    const VkAttachmentDescription attachments[] = {
        {.format = c.format,
         .samples = c.samples,
         .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
         .storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE,
         .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
         .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
         .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
         .finalLayout = msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : c.finalLayout},
        {.format = c.format,
         .samples = VK_SAMPLE_COUNT_1_BIT,
         .loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE, // every pixel is overwritten by the resolve
         .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
         .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
         .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
         .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
         .finalLayout = c.finalLayout},
    };
    const VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkAttachmentReference resolve{1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkSubpassDescription subpass{
        .pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
        .colorAttachmentCount = 1,
        .pColorAttachments = &colour,
        .pResolveAttachments = msaa ? &resolve : nullptr,
    };
    //> dependencies
    const VkSubpassDependency dependencies[] = {
        // In: the layout transition and our writes wait for (a) the acquire semaphore, whose wait
        // stage is COLOR_ATTACHMENT_OUTPUT, (b) the previous frame's colour writes to the same
        // image (write-after-write) and (c) a previous read-back copy of it (write-after-read).
        {.srcSubpass = VK_SUBPASS_EXTERNAL,
         .dstSubpass = 0,
         .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
         .dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
         .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
         .dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT},
        // Out: a read-back copy after the pass sees the finished (resolved) colour.
        {.srcSubpass = 0,
         .dstSubpass = VK_SUBPASS_EXTERNAL,
         .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
         .dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT,
         .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
         .dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT},
    };
    //< dependencies
    const VkRenderPassCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
        .attachmentCount = msaa ? 2u : 1u,
        .pAttachments = attachments,
        .subpassCount = 1,
        .pSubpasses = &subpass,
        .dependencyCount = 2,
        .pDependencies = dependencies,
    };
    VkRenderPass pass = VK_NULL_HANDLE;
    VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
    return pass;
}
//< create-render-pass

std::vector<VkFramebuffer> createFramebuffers(VkDevice device, VkRenderPass pass, const std::vector<VkImageView>& targets,
                                              VkExtent2D extent, VkImageView msaaView) {
    std::vector<VkFramebuffer> framebuffers;
    for (VkImageView target : targets) {
        const VkImageView views[] = {msaaView ? msaaView : target, target};
        const VkFramebufferCreateInfo info{
            .sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
            .renderPass = pass,
            .attachmentCount = msaaView ? 2u : 1u,
            .pAttachments = views,
            .width = extent.width,
            .height = extent.height,
            .layers = 1,
        };
        framebuffers.push_back(VK_NULL_HANDLE);
        VK_CHECK(vkCreateFramebuffer(device, &info, nullptr, &framebuffers.back()));
    }
    return framebuffers;
}

void destroyFramebuffers(VkDevice device, std::vector<VkFramebuffer>& framebuffers) {
    for (VkFramebuffer f : framebuffers) vkDestroyFramebuffer(device, f, nullptr);
    framebuffers.clear();
}

} // namespace vkt
