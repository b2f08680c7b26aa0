// Chapter 03: the swapchain, and the pure choices behind it (format, present mode, extent, count).
#pragma once

#include "options.hpp"
#include "owner.hpp"

#include <vulkan/vulkan.h>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vkt {

using ImageView = DeviceObject<VkImageView, vkDestroyImageView>;

// A 2D view of the first `mipLevels` levels and the first layer of `image`: for swapchain and our
// own images alike.
ImageView createImageView(VkDevice device, VkImage image, VkFormat format,
                          VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT, uint32_t mipLevels = 1);

struct SurfaceSupport {
    VkSurfaceCapabilitiesKHR capabilities{};
    std::vector<VkSurfaceFormatKHR> formats;
    std::vector<VkPresentModeKHR> presentModes;
};
SurfaceSupport querySurfaceSupport(VkPhysicalDevice device, VkSurfaceKHR surface);

VkSurfaceFormatKHR chooseSurfaceFormat(const std::vector<VkSurfaceFormatKHR>& formats);
// The requested mode if offered, else FIFO (always offered); `note` says when it fell back.
VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& modes, VkPresentModeKHR wanted,
                                   std::string* note);
VkExtent2D chooseExtent(const VkSurfaceCapabilitiesKHR& caps, Extent2D framebuffer);
uint32_t chooseImageCount(const VkSurfaceCapabilitiesKHR& caps);

// A swapchain (its owner base: `swapchain.handle` is the VkSwapchainKHR), the images it owns
// and a view of each. Move-only; the views go before the swapchain, also when an assignment
// replaces it (the recreated swapchain replacing the old one).
using SwapchainHandle = DeviceObject<VkSwapchainKHR, vkDestroySwapchainKHR>;
struct Swapchain : SwapchainHandle {
    Swapchain() = default;
    Swapchain(Swapchain&&) noexcept = default;
    // A defaulted assignment would replace the base's handle first, destroying the old swapchain
    // before the views of its images: the old views go first.
    Swapchain& operator=(Swapchain&& other) noexcept {
        if (this == &other) return *this;
        views = std::move(other.views);
        SwapchainHandle::operator=(std::move(other));
        format = other.format;
        extent = other.extent;
        presentMode = other.presentMode;
        images = std::move(other.images);
        return *this;
    }

    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
    std::vector<VkImage> images; // the swapchain's, destroyed with it
    std::vector<ImageView> views;
};

struct SwapchainRequest {
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    Extent2D framebuffer;
    VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
    uint32_t graphicsFamily = 0;
    uint32_t presentFamily = 0;
    VkSwapchainKHR oldSwapchain = VK_NULL_HANDLE; // handed over on recreation
    bool readback = false;                        // the images are copied back (--output): every pixel must be rendered
    VkImageUsageFlags extraUsage = 0;             // what the chapter's commands need besides rendering to them
};

// OPAQUE when the surface supports it (the window shows our colour, not what lies behind it),
// else the first mode it does support: the spec guarantees at least one bit.
VkCompositeAlphaFlagBitsKHR chooseCompositeAlpha(VkCompositeAlphaFlagsKHR supported);
// The formats a frame can be read back from: 8-bit RGBA or BGRA, four bytes per pixel.
bool readableFormat(VkFormat format);
// Every choice of the create info, from the request and what the surface supports: pure, so the
// tests can check it on invented surfaces. pQueueFamilyIndices is left for the caller to point at
// `families`.
struct SwapchainInfo {
    VkSwapchainCreateInfoKHR info{};
    std::array<uint32_t, 2> families{};
};
SwapchainInfo swapchainInfo(const SwapchainRequest& request, const SurfaceSupport& support);
Swapchain createSwapchain(const SwapchainRequest& request);

} // namespace vkt
