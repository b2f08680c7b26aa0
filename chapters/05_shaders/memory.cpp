#include "memory.hpp"

#include "check.hpp"
#include "device.hpp"
#include "vk_text.hpp"

#include <utility>

namespace vkt {

//> find-memory-type
std::optional<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits,
                                       VkMemoryPropertyFlags required) {
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & required) == required) return i;
    return std::nullopt;
}
//< find-memory-type

uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits,
                          VkMemoryPropertyFlags required, const char* what) {
    if (const auto type = findMemoryType(props, typeBits, required)) return *type;
    std::string allowed;
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if (typeBits & (1u << i))
            allowed += (allowed.empty() ? "" : ", ") + std::to_string(i) + " (" +
                       memoryPropertyString(props.memoryTypes[i].propertyFlags) + ")";
    throw Error(std::string("no memory type for the ") + what + " is " + memoryPropertyString(required) +
                "; the types it may use: " + (allowed.empty() ? "none" : allowed));
}

namespace {
DeviceMemory allocate(const Device& device, const VkMemoryRequirements& req, VkMemoryPropertyFlags properties,
                      VkMemoryPropertyFlags* actual, const char* what) {
    VkPhysicalDeviceMemoryProperties props{};
    vkGetPhysicalDeviceMemoryProperties(device.physical, &props);
    const uint32_t type = chooseMemoryType(props, req.memoryTypeBits, properties, what);
    if (actual) *actual = props.memoryTypes[type].propertyFlags;
    const VkMemoryAllocateInfo info{
        .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size, .memoryTypeIndex = type};
    DeviceMemory memory(device.handle);
    VK_CHECK(vkAllocateMemory(device.handle, &info, nullptr, &memory.handle));
    return memory;
}
} // namespace

Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                    VkMemoryPropertyFlags properties) {
    Buffer b;
    b.parent = device.handle;
    b.size = size;
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, .size = size, .usage = usage};
    VK_CHECK(vkCreateBuffer(device.handle, &info, nullptr, &b.handle));
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(device.handle, b.handle, &req);
    VkMemoryPropertyFlags actual = 0;
    b.memory = allocate(device, req, properties, &actual, "buffer");
    VK_CHECK(vkBindBufferMemory(device.handle, b.handle, b.memory, 0));
    if (actual & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
        VK_CHECK(vkMapMemory(device.handle, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    b.coherent = (actual & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    return b;
}

void Buffer::invalidate() const {
    if (coherent || !mapped) return;
    const VkMappedMemoryRange range{
        .sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, .memory = memory, .offset = 0, .size = VK_WHOLE_SIZE};
    VK_CHECK(vkInvalidateMappedMemoryRanges(parent, 1, &range));
}

Image createImage2D(const Device& device, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkSampleCountFlagBits samples, VkImageAspectFlags aspect, uint32_t mipLevels) {
    Image img;
    img.parent = device.handle;
    img.format = format;
    img.extent = extent;
    img.mipLevels = mipLevels;
    const VkImageCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
        .imageType = VK_IMAGE_TYPE_2D,
        .format = format,
        .extent = {extent.width, extent.height, 1},
        .mipLevels = mipLevels,
        .arrayLayers = 1,
        .samples = samples,
        .tiling = VK_IMAGE_TILING_OPTIMAL,
        .usage = usage,
        .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
    };
    VK_CHECK(vkCreateImage(device.handle, &info, nullptr, &img.handle));
    VkMemoryRequirements req{};
    vkGetImageMemoryRequirements(device.handle, img.handle, &req);
    img.memory = allocate(device, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, nullptr, "image");
    VK_CHECK(vkBindImageMemory(device.handle, img.handle, img.memory, 0));
    img.view = createImageView(device.handle, img.handle, format, aspect, mipLevels);
    return img;
}

void copyToHostBarrier(VkCommandBuffer cmd) {
    const VkMemoryBarrier2 toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                  .srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                                  .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                  .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                  .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
    const VkDependencyInfo dep{
        .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &toHost};
    vkCmdPipelineBarrier2(cmd, &dep);
}

void copyImageToBuffer(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer, uint32_t mipLevel) {
    const VkBufferImageCopy region{
        .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mipLevel, 0, 1},
        .imageExtent = {extent.width, extent.height, 1},
    };
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
}

} // namespace vkt
