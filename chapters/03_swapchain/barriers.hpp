// Chapter 03: synchronization2 image barriers (layout transitions with the stages and accesses
// they order).
#pragma once

#include "owner.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>

namespace vkt {

// The owners of the objects a submission needs (common/owner.hpp's template).
using CommandPool = DeviceObject<VkCommandPool, vkDestroyCommandPool>;
using Fence = DeviceObject<VkFence, vkDestroyFence>;
using Semaphore = DeviceObject<VkSemaphore, vkDestroySemaphore>;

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

} // namespace vkt
