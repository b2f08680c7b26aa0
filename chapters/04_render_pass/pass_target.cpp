#include "pass_target.hpp"

#include "frames.hpp"

#include <utility>

namespace vkt {

PassTarget::PassTarget(VkDevice device, RenderPassDesc desc, bool dynamic, FramebufferSet::Resize resize,
                       Attachments attachments)
    : desc_(std::move(desc)), resize_(std::move(resize)), attachments_(std::move(attachments)) {
    if (dynamic) return;
    pass_ = createRenderPass(device, desc_);
    framebuffers_.emplace(device, pass_.handle, resize_, [this](VkImageView target) {
        std::vector<VkImageView> views;
        for (const PassImage& a :
             attachments_ ? attachments_({VK_NULL_HANDLE, target}) : std::vector{PassImage{{}, target}})
            views.push_back(a.view);
        return views;
    });
}

bool useDynamicRendering(const Options& options, DeviceRequirements& needs) {
    const bool dynamic = options.has("--dynamic-rendering");
    if (dynamic) needs.requiredFeatures.push_back(Feature::DynamicRendering);
    return dynamic;
}

bool hasStencil(VkFormat f) {
    return f == VK_FORMAT_D16_UNORM_S8_UINT || f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

namespace {

// How the subpass uses attachment `i`: its layout there, and the stage and access of that use.
struct Use {
    ImageState state;
    VkImageAspectFlags aspect;
};
Use useOf(const RenderPassDesc& d, uint32_t i) {
    if (d.depth && d.depth->attachment == i) {
        const VkFormat f = d.attachments[i].format;
        return {{d.depth->layout,
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
                VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT) |
                    (hasStencil(f) ? VkImageAspectFlags(VK_IMAGE_ASPECT_STENCIL_BIT) : 0u)};
    }
    // The colour attachment and the resolve target: a resolve writes in COLOR_ATTACHMENT_OUTPUT.
    const VkImageLayout layout = d.resolve && d.resolve->attachment == i ? d.resolve->layout : d.colour.layout;
    return {{layout, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
             VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
            VK_IMAGE_ASPECT_COLOR_BIT};
}

} // namespace

void PassTarget::begin(const FrameLoop& loop, VkCommandBuffer cmd, uint32_t imageIndex, PassImage target,
                       VkExtent2D extent, std::initializer_list<VkClearValue> clears) {
    if (framebuffers_) {
        beginRenderPass(cmd, pass_, framebuffers_->get(loop, imageIndex), extent, clears);
        return;
    }
    if (recreations_ != loop.recreations()) { // the attachments that follow the target's size
        if (resize_) resize_(loop.extent());
        recreations_ = loop.recreations();
    }
    current_ = attachments_ ? attachments_(target) : std::vector<PassImage>{target};
    //> rendering-in
    // In: each attachment from its initial layout to the subpass's, after what the incoming
    // dependency waits for.
    for (uint32_t i = 0; i < current_.size(); ++i) {
        const Use use = useOf(desc_, i);
        imageBarrier(cmd, current_[i].image,
                     {desc_.attachments[i].initialLayout, desc_.in.srcStages, desc_.in.srcAccess}, use.state,
                     use.aspect);
    }
    //< rendering-in
    //> rendering-attachments
    auto attachment = [&](uint32_t i) {
        const VkAttachmentDescription2& a = desc_.attachments[i];
        return VkRenderingAttachmentInfo{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                         .imageView = current_[i].view,
                                         .imageLayout = useOf(desc_, i).state.layout,
                                         .loadOp = a.loadOp,
                                         .storeOp = a.storeOp,
                                         .clearValue = i < clears.size() ? clears.begin()[i] : VkClearValue{}};
    };
    VkRenderingAttachmentInfo colour = attachment(desc_.colour.attachment);
    if (desc_.resolve) { // the render pass's resolve attachment: averaged into at the end
        colour.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        colour.resolveImageView = current_[desc_.resolve->attachment].view;
        colour.resolveImageLayout = desc_.resolve->layout;
    }
    //< rendering-attachments
    const std::optional<VkRenderingAttachmentInfo> depth =
        desc_.depth ? std::optional(attachment(desc_.depth->attachment)) : std::nullopt;
    // A format with stencil: the same view and layout, with the description's stencil operations.
    const bool stencil = depth && hasStencil(desc_.attachments[desc_.depth->attachment].format);
    std::optional<VkRenderingAttachmentInfo> stencilInfo;
    if (stencil) {
        stencilInfo = *depth;
        stencilInfo->loadOp = desc_.attachments[desc_.depth->attachment].stencilLoadOp;
        stencilInfo->storeOp = desc_.attachments[desc_.depth->attachment].stencilStoreOp;
    }
    //> rendering-info
    const VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                    .renderArea = {{0, 0}, extent},
                                    .layerCount = 1,
                                    .colorAttachmentCount = 1,
                                    .pColorAttachments = &colour,
                                    .pDepthAttachment = depth ? &*depth : nullptr,
                                    .pStencilAttachment = stencil ? &*stencilInfo : nullptr};
    vkCmdBeginRendering(cmd, &rendering);
    //< rendering-info
}

void PassTarget::end(VkCommandBuffer cmd) {
    if (framebuffers_) {
        vkCmdEndRenderPass(cmd);
        return;
    }
    //> rendering-out
    vkCmdEndRendering(cmd);
    // Out: each attachment the pass keeps (stored, or resolved into) to its final layout, before
    // what the outgoing dependency lets follow.
    for (uint32_t i = 0; i < current_.size(); ++i) {
        const VkAttachmentDescription2& a = desc_.attachments[i];
        if (a.storeOp != VK_ATTACHMENT_STORE_OP_STORE && a.stencilStoreOp != VK_ATTACHMENT_STORE_OP_STORE) continue;
        const Use use = useOf(desc_, i);
        const ImageState written{use.state.layout, use.state.stage,
                                 use.state.access & (VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT)};
        imageBarrier(cmd, current_[i].image, written, {a.finalLayout, desc_.out.dstStages, desc_.out.dstAccess},
                     use.aspect);
    }
    //< rendering-out
}

} // namespace vkt
