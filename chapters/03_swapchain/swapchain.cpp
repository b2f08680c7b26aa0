#include "swapchain.hpp"

#include "barriers.hpp"
#include "check.hpp"
#include "enumerate.hpp"
#include "vk_text.hpp"

#include <algorithm>
#include <utility>

namespace vkt {

SurfaceSupport querySurfaceSupport(VkPhysicalDevice device, VkSurfaceKHR surface) {
    SurfaceSupport s;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device, surface, &s.capabilities));
    s.formats =
        enumerate<VkSurfaceFormatKHR>("vkGetPhysicalDeviceSurfaceFormatsKHR", [&](uint32_t* n, VkSurfaceFormatKHR* f) {
            return vkGetPhysicalDeviceSurfaceFormatsKHR(device, surface, n, f);
        });
    s.presentModes =
        enumerate<VkPresentModeKHR>("vkGetPhysicalDeviceSurfacePresentModesKHR", [&](uint32_t* n, VkPresentModeKHR* m) {
            return vkGetPhysicalDeviceSurfacePresentModesKHR(device, surface, n, m);
        });
    if (s.formats.empty() || s.presentModes.empty()) throw Error("the surface offers no formats or no present modes");
    return s;
}

//> choose-format
VkSurfaceFormatKHR chooseSurfaceFormat(const std::vector<VkSurfaceFormatKHR>& formats) {
    // An _SRGB format makes the hardware encode linear shader output to sRGB on every write.
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    // Otherwise an 8-bit format that can still be read back, then whatever comes first.
    for (const VkSurfaceFormatKHR& f : formats)
        if (readableFormat(f.format)) return f;
    return formats.front();
}
//< choose-format

VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& modes, VkPresentModeKHR wanted,
                                   std::string* note) {
    if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
    if (note) *note = std::string("present mode ") + presentModeName(wanted) + " is not offered; using fifo";
    return VK_PRESENT_MODE_FIFO_KHR; // the one mode every implementation must offer
}

//> choose-extent
VkExtent2D chooseExtent(const VkSurfaceCapabilitiesKHR& caps, Extent2D framebuffer) {
    // 0xFFFFFFFF means "the surface takes the swapchain's size": then the framebuffer size decides.
    if (caps.currentExtent.width != UINT32_MAX) return caps.currentExtent;
    return {std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width),
            std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
}
//< choose-extent

uint32_t chooseImageCount(const VkSurfaceCapabilitiesKHR& caps) {
    // One more than the minimum, so that while the presentation engine holds its minimum the
    // application still has an image to render into. Under FIFO the CPU still waits when it runs
    // ahead of the display: the queue of presents is full and vkAcquireNextImageKHR blocks.
    uint32_t count = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount); // 0: no upper limit
    return count;
}

VkCompositeAlphaFlagBitsKHR chooseCompositeAlpha(VkCompositeAlphaFlagsKHR supported) {
    for (VkCompositeAlphaFlagBitsKHR mode :
         {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
          VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (supported & mode) return mode;
    return VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR; // not reached on a conformant implementation
}

bool readableFormat(VkFormat f) {
    return f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM || f == VK_FORMAT_R8G8B8A8_SRGB ||
           f == VK_FORMAT_R8G8B8A8_UNORM;
}

SwapchainInfo swapchainInfo(const SwapchainRequest& r, const SurfaceSupport& support) {
    const VkSurfaceFormatKHR format = chooseSurfaceFormat(support.formats);
    SwapchainInfo out;
    out.families = {r.graphicsFamily, r.presentFamily};
    const bool shared = r.graphicsFamily != r.presentFamily; // two families: let both use the images
    //> swapchain-info
    out.info = {
        .sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
        .surface = r.surface,
        .minImageCount = chooseImageCount(support.capabilities),
        .imageFormat = format.format,
        .imageColorSpace = format.colorSpace,
        .imageExtent = chooseExtent(support.capabilities, r.framebuffer),
        .imageArrayLayers = 1,
        // Only what is used: a surface need support no more than COLOR_ATTACHMENT. TRANSFER_SRC to
        // read the last frame back (--output), and what the chapter asks for (chapter 03 clears
        // with a transfer command: TRANSFER_DST).
        .imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                      (r.readback ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : 0u) | r.extraUsage,
        .imageSharingMode = shared ? VK_SHARING_MODE_CONCURRENT : VK_SHARING_MODE_EXCLUSIVE,
        .queueFamilyIndexCount = shared ? 2u : 0u,
        .pQueueFamilyIndices = nullptr, // set by the caller to out.families, which it keeps alive
        .preTransform = support.capabilities.currentTransform,
        .compositeAlpha = chooseCompositeAlpha(support.capabilities.supportedCompositeAlpha),
        .presentMode = r.presentMode,
        // VK_TRUE lets the driver skip pixels another window hides; a read-back needs them all.
        .clipped = r.readback ? VK_FALSE : VK_TRUE,
        .oldSwapchain = r.oldSwapchain, // may let the implementation reuse resources
    };
    //< swapchain-info
    const VkImageUsageFlags missing = out.info.imageUsage & ~support.capabilities.supportedUsageFlags;
    if (missing & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT)
        throw Error("the surface does not support rendering to its images (COLOR_ATTACHMENT usage)");
    if (missing & VK_IMAGE_USAGE_TRANSFER_SRC_BIT)
        throw Error("--output reads the frame back with a copy, and the surface does not support TRANSFER_SRC usage "
                    "for its images: render headless (--headless) to write an image");
    if (missing)
        throw Error("the surface does not support the image usage this chapter needs (" + std::to_string(missing) +
                    "): the chapter cannot run in a window here");
    return out;
}

Swapchain createSwapchain(const SwapchainRequest& r) {
    SwapchainInfo chosen = swapchainInfo(r, querySurfaceSupport(r.physical, r.surface));
    if (chosen.info.queueFamilyIndexCount > 0) chosen.info.pQueueFamilyIndices = chosen.families.data();
    Swapchain s;
    s.parent = r.device;
    s.format = chosen.info.imageFormat;
    s.extent = chosen.info.imageExtent;
    s.presentMode = r.presentMode;
    //> swapchain-images
    VK_CHECK(vkCreateSwapchainKHR(r.device, &chosen.info, nullptr, &s.handle));

    s.images = enumerate<VkImage>("vkGetSwapchainImagesKHR", [&](uint32_t* n, VkImage* images) {
        return vkGetSwapchainImagesKHR(r.device, s.handle, n, images);
    });
    for (VkImage image : s.images) s.views.push_back(createImageView(r.device, image, s.format));
    //< swapchain-images
    return s;
}

ImageView createImageView(VkDevice device, VkImage image, VkFormat format, VkImageAspectFlags aspect,
                          uint32_t mipLevels) {
    const VkImageViewCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
        .image = image,
        .viewType = VK_IMAGE_VIEW_TYPE_2D,
        .format = format,
        .subresourceRange = {aspect, 0, mipLevels, 0, 1},
    };
    ImageView view(device);
    VK_CHECK(vkCreateImageView(device, &info, nullptr, &view.handle));
    return view;
}

} // namespace vkt
