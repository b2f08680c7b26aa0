// Chapter 05: device memory. The storage image the compute shader writes is the first image this
// project creates itself, and the buffer it is copied into the first buffer, so memory type choice,
// a buffer or image bound to its own allocation, and the copy the host reads are taught here.
#pragma once

#include "swapchain.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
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

using DeviceMemory = DeviceObject<VkDeviceMemory, vkFreeMemory>;

// Move-assignment for an owner that holds owners of its own (a buffer or an image with its
// memory): what `self` held goes as its destructor takes it, the members first and its own handle
// last, and then `other` moves in, so an assignment releases in the destructor's order.
template <typename T> T& replaceOwner(T& self, T&& other) noexcept {
    if (&self != &other) {
        self.~T();
        std::construct_at(&self, std::move(other));
    }
    return self;
}

//> buffer
// A buffer (its owner base: `buffer.handle` is the VkBuffer) and its own memory, mapped when
// host-visible. Move-only. The memory is freed just before the buffer is destroyed, which the
// specification allows: memory may be freed while still bound, as long as the buffer is not
// used again.
struct Buffer : DeviceObject<VkBuffer, vkDestroyBuffer> {
    Buffer() = default;
    Buffer(Buffer&&) noexcept = default;
    Buffer& operator=(Buffer&& other) noexcept { return replaceOwner(*this, std::move(other)); }

    DeviceMemory memory;
    VkDeviceSize size = 0;
    void* mapped = nullptr; // unmapped implicitly when the memory is freed
    bool coherent = false;

    void invalidate() const; // make device writes visible to the host (no-op when coherent)
};
//< buffer
Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                    VkMemoryPropertyFlags properties);

// A 2D image (its owner base: `image.handle` is the VkImage) with one layer and `mipLevels`
// levels, its own memory and a view. Move-only; the view goes first, then the memory, then the
// image, also when an assignment replaces it.
struct Image : DeviceObject<VkImage, vkDestroyImage> {
    Image() = default;
    Image(Image&&) noexcept = default;
    Image& operator=(Image&& other) noexcept { return replaceOwner(*this, std::move(other)); }

    DeviceMemory memory;
    ImageView view;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    uint32_t mipLevels = 1;
};
// The view covers every mip level.
Image createImage2D(const Device& device, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT, uint32_t mipLevels = 1);

// Makes a copy's writes visible to the host, which reads the buffer after waiting for a fence.
void copyToHostBarrier(VkCommandBuffer cmd);

// Copies a colour image (in TRANSFER_SRC_OPTIMAL) into a buffer, tightly packed.
void copyImageToBuffer(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer, uint32_t mipLevel = 0);

} // namespace vkt
