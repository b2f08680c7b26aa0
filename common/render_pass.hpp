// Chapter 04: a render pass with one colour attachment (optionally multisampled with a resolve),
// and a framebuffer per target image.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

namespace vkt {

struct RenderPassConfig {
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR; // FrameLoop::finalLayout()
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;       // > 1: render to a multisampled image, resolve into the target
};
VkRenderPass createRenderPass(VkDevice device, const RenderPassConfig& config);

// One framebuffer per target view. With MSAA, `msaaView` is attachment 0 and the target the resolve.
std::vector<VkFramebuffer> createFramebuffers(VkDevice device, VkRenderPass pass, const std::vector<VkImageView>& targets,
                                              VkExtent2D extent, VkImageView msaaView = VK_NULL_HANDLE);
void destroyFramebuffers(VkDevice device, std::vector<VkFramebuffer>& framebuffers);

} // namespace vkt
