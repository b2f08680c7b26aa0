#include "render_pass.hpp"

#include "error.hpp"
#include "frames.hpp"
#include "barriers.hpp"
#include "memory.hpp"

#include <utility>

namespace vkt {

//> create-render-pass
VkRenderPass createRenderPass(VkDevice device, const RenderPassConfig& c) {
    const bool msaa = c.samples != VK_SAMPLE_COUNT_1_BIT;
    const bool depth = c.depthFormat != VK_FORMAT_UNDEFINED;
    std::vector<VkAttachmentDescription> attachments;
    // The colour attachment is drawn into. CLEAR: its old contents are not loaded (cheaper than
    // LOAD). UNDEFINED initial layout: we don't care what was there. Without MSAA it is the target
    // itself, stored and left in the layout that presentation or the read-back expects. With MSAA
    // it is a multisampled image whose samples are discarded after being resolved.
    attachments.push_back({.format = c.format,
                           .samples = c.samples,
                           .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                           .storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE,
                           .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                           .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                           .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                           .finalLayout = msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : c.finalLayout});
    const VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    if (depth) // cleared every frame and never needed afterwards: DONT_CARE saves the store
        attachments.push_back({.format = c.depthFormat,
                               .samples = c.samples,
                               .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                               .storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                               .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                               .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                               .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                               .finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL});
    const VkAttachmentReference resolve{static_cast<uint32_t>(attachments.size()), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    if (msaa)
        attachments.push_back({.format = c.format,
                               .samples = VK_SAMPLE_COUNT_1_BIT,
                               .loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE, // every pixel is overwritten by the resolve
                               .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                               .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                               .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                               .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                               .finalLayout = c.finalLayout});
    const VkSubpassDescription subpass{
        .pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
        .colorAttachmentCount = 1,
        .pColorAttachments = &colour,
        .pResolveAttachments = msaa ? &resolve : nullptr,
        .pDepthStencilAttachment = depth ? &depthRef : nullptr,
    };
    //> dependencies
    const VkPipelineStageFlags depthStages =
        depth ? VkPipelineStageFlags{VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT} : 0u;
    const VkAccessFlags depthWrite = depth ? VkAccessFlags{VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT} : 0u;
    const VkAccessFlags depthReadWrite = depth ? VkAccessFlags{VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT} | depthWrite : 0u;
    const VkSubpassDependency dependencies[] = {
        // In: the layout transitions and our writes wait for (a) the acquire semaphore, whose wait
        // stage is COLOR_ATTACHMENT_OUTPUT, (b) the previous frame's colour writes to the same
        // image (write-after-write), (c) a previous read-back copy of it (write-after-read) and,
        // with depth, (d) the previous frame's depth writes: all frames in flight share one depth
        // image, so its clear must wait for the last frame's depth tests (write-after-write).
        {.srcSubpass = VK_SUBPASS_EXTERNAL,
         .dstSubpass = 0,
         .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT | depthStages,
         .dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | depthStages,
         .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | depthWrite,
         .dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | depthReadWrite},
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
        .attachmentCount = static_cast<uint32_t>(attachments.size()),
        .pAttachments = attachments.data(),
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

FramebufferSet::~FramebufferSet() { destroy(); }

void FramebufferSet::destroy() {
    for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(device_, f, nullptr);
    framebuffers_.clear();
}

VkFramebuffer FramebufferSet::get(FrameLoop& loop, uint32_t imageIndex) {
    if (generation_ != loop.generation()) {
        loop.waitIdle(); // the old framebuffers may still be in use by frames in flight
        destroy();
        const VkExtent2D extent = loop.extent();
        if (resize_) resize_(extent);
        for (VkImageView target : loop.views()) {
            const std::vector<VkImageView> views = attachments_ ? attachments_(target) : std::vector<VkImageView>{target};
            const VkFramebufferCreateInfo info{
                .sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                .renderPass = pass_,
                .attachmentCount = static_cast<uint32_t>(views.size()),
                .pAttachments = views.data(),
                .width = extent.width,
                .height = extent.height,
                .layers = 1,
            };
            framebuffers_.push_back(VK_NULL_HANDLE);
            VK_CHECK(vkCreateFramebuffer(device_, &info, nullptr, &framebuffers_.back()));
        }
        generation_ = loop.generation();
    }
    return framebuffers_.at(imageIndex);
}

} // namespace vkt
