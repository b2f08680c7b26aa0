#include "multisample.hpp"

namespace vkt {

//> add-multisampling-impl
uint32_t addMultisampling(RenderPassDesc& desc, VkSampleCountFlagBits samples) {
    VkAttachmentDescription2& colour = desc.attachments[0];
    const VkImageLayout targetLayout = colour.finalLayout;
    // The samples are needed only until the resolve has averaged them into the target: not stored.
    colour.samples = samples;
    colour.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    colour.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    const uint32_t index = static_cast<uint32_t>(desc.attachments.size());
    desc.attachments.push_back({.sType = VK_STRUCTURE_TYPE_ATTACHMENT_DESCRIPTION_2,
                                .format = colour.format,
                                .samples = VK_SAMPLE_COUNT_1_BIT,
                                .loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE, // every pixel is overwritten by the resolve
                                .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                                .finalLayout = targetLayout});
    // The resolve writes the target in COLOR_ATTACHMENT_OUTPUT, which the description's
    // dependencies (chapter 04's, and what the HDR pass adds) already order.
    desc.resolve = attachmentReference(index, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    return index;
}
//< add-multisampling-impl

} // namespace vkt
