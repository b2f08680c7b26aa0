#include "gpu.hpp"

#include "device.hpp"
#include "error.hpp"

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

uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits, VkMemoryPropertyFlags required,
                          const char* what) {
    if (const auto type = findMemoryType(props, typeBits, required)) return *type;
    std::string allowed;
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if (typeBits & (1u << i)) allowed += (allowed.empty() ? "" : ", ") + std::to_string(i) + " (" + memoryPropertyString(props.memoryTypes[i].propertyFlags) + ")";
    throw Error(std::string("no memory type for the ") + what + " is " + memoryPropertyString(required) +
                "; the types it may use: " + (allowed.empty() ? "none" : allowed));
}

namespace {
VkDeviceMemory allocate(const Device& device, const VkMemoryRequirements& req, VkMemoryPropertyFlags properties,
                        VkMemoryPropertyFlags* actual, const char* what) {
    VkPhysicalDeviceMemoryProperties props{};
    vkGetPhysicalDeviceMemoryProperties(device.physical, &props);
    const uint32_t type = chooseMemoryType(props, req.memoryTypeBits, properties, what);
    if (actual) *actual = props.memoryTypes[type].propertyFlags;
    const VkMemoryAllocateInfo info{
        .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size, .memoryTypeIndex = type};
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateMemory(device.handle, &info, nullptr, &memory));
    return memory;
}
} // namespace

Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags properties) {
    Buffer b;
    b.device = device.handle;
    b.size = size;
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, .size = size, .usage = usage};
    VK_CHECK(vkCreateBuffer(device.handle, &info, nullptr, &b.handle));
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(device.handle, b.handle, &req);
    VkMemoryPropertyFlags actual = 0;
    b.memory = allocate(device, req, properties, &actual, "buffer");
    VK_CHECK(vkBindBufferMemory(device.handle, b.handle, b.memory, 0));
    if (actual & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) VK_CHECK(vkMapMemory(device.handle, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    b.coherent = (actual & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    return b;
}

void Buffer::invalidate() const {
    if (coherent || !mapped) return;
    const VkMappedMemoryRange range{.sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, .memory = memory, .offset = 0, .size = VK_WHOLE_SIZE};
    VK_CHECK(vkInvalidateMappedMemoryRanges(device, 1, &range));
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        reset();
        device = o.device;
        handle = std::exchange(o.handle, VK_NULL_HANDLE);
        memory = std::exchange(o.memory, VK_NULL_HANDLE);
        size = o.size;
        mapped = std::exchange(o.mapped, nullptr);
        coherent = o.coherent;
    }
    return *this;
}

void Buffer::reset() {
    if (handle != VK_NULL_HANDLE) vkDestroyBuffer(device, handle, nullptr);
    if (memory != VK_NULL_HANDLE) vkFreeMemory(device, memory, nullptr); // unmaps implicitly
    handle = VK_NULL_HANDLE;
    memory = VK_NULL_HANDLE;
    mapped = nullptr;
}

Buffer::~Buffer() { reset(); }

Image createImage2D(const Device& device, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkSampleCountFlagBits samples, VkImageAspectFlags aspect, uint32_t mipLevels) {
    Image img;
    img.device = device.handle;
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

VkImageView createImageView(VkDevice device, VkImage image, VkFormat format, VkImageAspectFlags aspect, uint32_t mipLevels) {
    const VkImageViewCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
        .image = image,
        .viewType = VK_IMAGE_VIEW_TYPE_2D,
        .format = format,
        .subresourceRange = {aspect, 0, mipLevels, 0, 1},
    };
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device, &info, nullptr, &view));
    return view;
}

Image& Image::operator=(Image&& o) noexcept {
    if (this != &o) {
        reset();
        device = o.device;
        handle = std::exchange(o.handle, VK_NULL_HANDLE);
        memory = std::exchange(o.memory, VK_NULL_HANDLE);
        view = std::exchange(o.view, VK_NULL_HANDLE);
        format = o.format;
        extent = o.extent;
        mipLevels = o.mipLevels;
    }
    return *this;
}

void Image::reset() {
    if (view != VK_NULL_HANDLE) vkDestroyImageView(device, view, nullptr);
    if (handle != VK_NULL_HANDLE) vkDestroyImage(device, handle, nullptr);
    if (memory != VK_NULL_HANDLE) vkFreeMemory(device, memory, nullptr);
    view = VK_NULL_HANDLE;
    handle = VK_NULL_HANDLE;
    memory = VK_NULL_HANDLE;
}

Image::~Image() { reset(); }

void submitAndWait(const Device& device, const std::function<void(VkCommandBuffer)>& record) {
    submitAndWait(device, device.families.graphics, device.graphics, record);
}

void submitAndWait(const Device& device, uint32_t family, VkQueue queue, const std::function<void(VkCommandBuffer)>& record) {
    const VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                           .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                           .queueFamilyIndex = family};
    VkCommandPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateCommandPool(device.handle, &poolInfo, nullptr, &pool));
    VkFence fence = VK_NULL_HANDLE;
    try {
        const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                .commandPool = pool,
                                                .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                .commandBufferCount = 1};
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VK_CHECK(vkAllocateCommandBuffers(device.handle, &alloc, &cmd));
        const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                             .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
        VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
        record(cmd);
        VK_CHECK(vkEndCommandBuffer(cmd));
        const VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VK_CHECK(vkCreateFence(device.handle, &fenceInfo, nullptr, &fence));
        const VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = cmd};
        const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .commandBufferInfoCount = 1, .pCommandBufferInfos = &cmdInfo};
        VK_CHECK(vkQueueSubmit2(queue, 1, &submit, fence));
        VK_CHECK(vkWaitForFences(device.handle, 1, &fence, VK_TRUE, UINT64_MAX));
    } catch (...) {
        vkDeviceWaitIdle(device.handle);
        if (fence) vkDestroyFence(device.handle, fence, nullptr);
        vkDestroyCommandPool(device.handle, pool, nullptr);
        throw;
    }
    vkDestroyFence(device.handle, fence, nullptr);
    vkDestroyCommandPool(device.handle, pool, nullptr);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, const ImageState& from, const ImageState& to, VkImageAspectFlags aspect) {
    imageBarrier(cmd, image, from, to, {aspect, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS});
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, const ImageState& from, const ImageState& to,
                  const VkImageSubresourceRange& range) {
    const VkImageMemoryBarrier2 barrier{
        .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
        .srcStageMask = from.stage,
        .srcAccessMask = from.access,
        .dstStageMask = to.stage,
        .dstAccessMask = to.access,
        .oldLayout = from.layout,
        .newLayout = to.layout,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .image = image,
        .subresourceRange = range,
    };
    const VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier};
    vkCmdPipelineBarrier2(cmd, &dep);
}

void copyToHostBarrier(VkCommandBuffer cmd) {
    const VkMemoryBarrier2 toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                      .srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                      .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                      .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
    const VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &toHost};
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
