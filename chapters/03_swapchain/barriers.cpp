#include "barriers.hpp"

namespace vkt {

void imageBarrier(VkCommandBuffer cmd, VkImage image, const ImageState& from, const ImageState& to,
                  VkImageAspectFlags aspect) {
    imageBarrier(cmd, image, from, to, {aspect, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS});
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, const ImageState& from, const ImageState& to,
                  const VkImageSubresourceRange& range) {
    //> image-barrier-fill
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
    const VkDependencyInfo dep{
        .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier};
    vkCmdPipelineBarrier2(cmd, &dep);
    //< image-barrier-fill
}

} // namespace vkt
