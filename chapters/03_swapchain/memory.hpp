// Chapter 03: device memory. The headless target is the first image this project creates itself
// and the read-back the first buffer, so memory type choice, a buffer or image bound to its own
// allocation, and image views are taught here. Chapter 07 builds device-local buffers on them.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <utility>

namespace vkt {

class Device;

// The first memory type allowed by `typeBits` (from VkMemoryRequirements) that has all of
// `required`; empty when none does. Pure: unit-testable with made-up properties.
std::optional<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits,
                                       VkMemoryPropertyFlags required);
// findMemoryType, or a vkt::Error naming `what`, the properties wanted and the types allowed.
uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits,
                          VkMemoryPropertyFlags required, const char* what);

// A 2D view of the first `mipLevels` levels and the first layer of `image`: for swapchain and our
// own images alike.
VkImageView createImageView(VkDevice device, VkImage image, VkFormat format,
                            VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT, uint32_t mipLevels = 1);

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
Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                    VkMemoryPropertyFlags properties);

// A 2D image (one layer, `mipLevels` levels: 1 unless chapter 08 asks for a chain) and its
// memory. Move-only.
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
                    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT, uint32_t mipLevels = 1);

} // namespace vkt
