// harness: safe to skip on a first read. The images that stand in for a swapchain's (offscreen.hpp).
#include "offscreen.hpp"

namespace vkt {

std::vector<Image> createOffscreenImages(const Device& device, VkExtent2D extent, VkFormat format,
                                         VkImageUsageFlags extraUsage, uint32_t count) {
    // TRANSFER_SRC so that the image can be read back (--output, --output-float).
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | extraUsage;
    std::vector<Image> images;
    for (uint32_t i = 0; i < count; ++i) images.push_back(createImage2D(device, extent, format, usage));
    return images;
}

} // namespace vkt
