// Chapter 04: a render pass with one colour attachment (optionally multisampled with a resolve,
// optionally with a depth attachment), and the framebuffers of the target images.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <vector>

namespace vkt {

class FrameLoop;
struct ImageState;

// Attachment order: 0 colour; then depth (when depthFormat is set); then the resolve target (MSAA).
struct RenderPassConfig {
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR; // FrameLoop::finalLayout()
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;       // > 1: render to a multisampled image, resolve into the target
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;                  // chapter 09: a depth buffer, cleared every frame
};
VkRenderPass createRenderPass(VkDevice device, const RenderPassConfig& config);

//> begin-render-pass
// Begins `pass` on `framebuffer` over the whole image, with one clear value per attachment that is
// cleared (colour first, then depth), recording inline (no secondary command buffers).
void beginRenderPass(VkCommandBuffer cmd, VkRenderPass pass, VkFramebuffer framebuffer, VkExtent2D extent,
                     std::initializer_list<VkClearValue> clears);
// How a render pass leaves the target image: in its final layout, last written by colour output.
ImageState renderPassResult(VkImageLayout finalLayout);
//< begin-render-pass

//> framebuffer-set
// One framebuffer per target image, rebuilt whenever the frame loop recreated its images (a new
// swapchain: new views, maybe a new size). `resize` runs first on each rebuild, to recreate the
// attachments whose size follows the target (MSAA colour, depth); `attachments` lists a
// framebuffer's views for one target view, in the render pass's order (default: the target alone).
class FramebufferSet {
public:
    using Resize = std::function<void(VkExtent2D)>;
    using Attachments = std::function<std::vector<VkImageView>(VkImageView target)>;
    FramebufferSet(VkDevice device, VkRenderPass pass, Resize resize = {}, Attachments attachments = {});
    FramebufferSet(const FramebufferSet&) = delete;
    FramebufferSet& operator=(const FramebufferSet&) = delete;
    ~FramebufferSet();

    VkFramebuffer get(FrameLoop& loop, uint32_t imageIndex);

private:
    void destroy();
    VkDevice device_;
    VkRenderPass pass_;
    Resize resize_;
    Attachments attachments_;
    std::vector<VkFramebuffer> framebuffers_;
    uint64_t generation_ = ~0ull;
};
//< framebuffer-set

} // namespace vkt
