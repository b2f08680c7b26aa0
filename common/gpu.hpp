// Chapter 03: the small GPU helpers every frame needs — memory type choice, a buffer or image with
// its memory, one-off command submission, and synchronization2 image barriers.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <optional>

namespace vkt {

class Device;

// The first memory type allowed by `typeBits` (from VkMemoryRequirements) that has all of
// `required`; empty when none does. Pure: unit-testable with made-up properties.
std::optional<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits,
                                       VkMemoryPropertyFlags required);
// findMemoryType, or a vkt::Error naming `what`, the properties wanted and the types allowed.
uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits, VkMemoryPropertyFlags required,
                          const char* what);

// A 2D view of one mip level and layer of `image`: for swapchain and our own images alike.
VkImageView createImageView(VkDevice device, VkImage image, VkFormat format, VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT,
                            uint32_t mipLevels = 1);

// A buffer and its memory, mapped when host-visible. Move-only.
struct Buffer {
    Buffer() = default;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    Buffer(Buffer&& o) noexcept { *this = std::move(o); }
    Buffer& operator=(Buffer&& o) noexcept;
    ~Buffer();

    VkDevice device = VK_NULL_HANDLE;
    VkBuffer handle = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr;
    bool coherent = false;

    void invalidate() const; // make device writes visible to the host (no-op when coherent)
private:
    void reset();
};
Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags properties);

// A 2D image (one mip level, one layer) and its memory. Move-only.
struct Image {
    Image() = default;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;
    Image(Image&& o) noexcept { *this = std::move(o); }
    Image& operator=(Image&& o) noexcept;
    ~Image();

    VkDevice device = VK_NULL_HANDLE;
    VkImage handle = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    uint32_t mipLevels = 1;
private:
    void reset();
};
// The view covers every mip level.
Image createImage2D(const Device& device, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT,
                    uint32_t mipLevels = 1);

// Records with `record`, submits to the graphics queue (or the queue of `family`) and waits: for
// uploads and read-backs outside the frame loop.
void submitAndWait(const Device& device, const std::function<void(VkCommandBuffer)>& record);
void submitAndWait(const Device& device, uint32_t family, VkQueue queue, const std::function<void(VkCommandBuffer)>& record);

// Where an image was last used: the layout it is in and the stage/access of that use.
struct ImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

//> image-barrier
// One synchronization2 barrier on a colour image: wait for `from` to finish, make its writes
// available, move to `to.layout`, and make them visible to `to`'s stage and access.
void imageBarrier(VkCommandBuffer cmd, VkImage image, const ImageState& from, const ImageState& to,
                  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT);
// The same for some mip levels only (mip generation moves one level at a time).
void imageBarrier(VkCommandBuffer cmd, VkImage image, const ImageState& from, const ImageState& to,
                  const VkImageSubresourceRange& range);
//< image-barrier

// Makes a copy's writes visible to the host, which reads the buffer after waiting for a fence.
void copyToHostBarrier(VkCommandBuffer cmd);

// Copies a colour image (in TRANSFER_SRC_OPTIMAL) into a buffer, tightly packed.
void copyImageToBuffer(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer, uint32_t mipLevel = 0);

} // namespace vkt
