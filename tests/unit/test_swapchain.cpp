// Chapter 03's surface choices, on made-up surface capabilities.
#include "error.hpp"
#include "swapchain.hpp"

#include <gtest/gtest.h>

TEST(CompositeAlpha, OpaqueWhenSupported) {
    EXPECT_EQ(vkt::chooseCompositeAlpha(VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR | VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR),
              VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR);
}

TEST(CompositeAlpha, FromTheSupportedBitsOnly) {
    // Wayland compositors and some Android surfaces offer no OPAQUE: a hard-coded OPAQUE is invalid.
    EXPECT_EQ(vkt::chooseCompositeAlpha(VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR), VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR);
    EXPECT_EQ(vkt::chooseCompositeAlpha(VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR),
              VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR);
}

TEST(SurfaceFormat, SrgbFirstThenReadable) {
    const std::vector<VkSurfaceFormatKHR> formats = {
        {VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR},
        {VK_FORMAT_R8G8B8A8_UNORM, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR},
        {VK_FORMAT_B8G8R8A8_SRGB, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR}};
    EXPECT_EQ(vkt::chooseSurfaceFormat(formats).format, VK_FORMAT_B8G8R8A8_SRGB);
    // Without an _SRGB format, a 4-byte format that --output can read back beats the first one.
    EXPECT_EQ(vkt::chooseSurfaceFormat({formats[0], formats[1]}).format, VK_FORMAT_R8G8B8A8_UNORM);
    EXPECT_FALSE(vkt::readableFormat(VK_FORMAT_A2B10G10R10_UNORM_PACK32));
}

namespace {
vkt::SurfaceSupport invented(VkCompositeAlphaFlagsKHR alpha) {
    vkt::SurfaceSupport s;
    s.capabilities.minImageCount = 2;
    s.capabilities.maxImageCount = 3;
    s.capabilities.currentExtent = {640, 480};
    s.capabilities.supportedUsageFlags =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    s.capabilities.supportedCompositeAlpha = alpha;
    s.formats = {{VK_FORMAT_B8G8R8A8_SRGB, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR}};
    s.presentModes = {VK_PRESENT_MODE_FIFO_KHR};
    return s;
}
} // namespace

TEST(SwapchainInfo, TransferUsageOnlyWhenUsed) {
    // A surface that offers only COLOR_ATTACHMENT can show frames; only a read-back needs more.
    vkt::SurfaceSupport support = invented(VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR);
    support.capabilities.supportedUsageFlags = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    EXPECT_EQ(vkt::swapchainInfo({}, support).info.imageUsage, VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT));
    EXPECT_THROW(vkt::swapchainInfo({.readback = true}, support), vkt::Error);
    EXPECT_THROW(vkt::swapchainInfo({.extraUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT}, support), vkt::Error);
    support.capabilities.supportedUsageFlags |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    EXPECT_EQ(vkt::swapchainInfo({.readback = true}, support).info.imageUsage,
              VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
}

TEST(SwapchainInfo, ClippedOnlyWhenNothingIsReadBack) {
    // Clipping lets the driver skip pixels another window covers: a read-back would see garbage.
    const vkt::SurfaceSupport support = invented(VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR);
    EXPECT_EQ(vkt::swapchainInfo({.readback = true}, support).info.clipped, VK_FALSE);
    EXPECT_EQ(vkt::swapchainInfo({.readback = false}, support).info.clipped, VK_TRUE);
}

TEST(SwapchainInfo, CompositeAlphaAndCountFromTheSurface) {
    const vkt::SwapchainInfo s = vkt::swapchainInfo({}, invented(VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR));
    EXPECT_EQ(s.info.compositeAlpha, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR);
    EXPECT_EQ(s.info.minImageCount, 3u);
    EXPECT_EQ(s.info.imageExtent.width, 640u);
    EXPECT_EQ(s.info.imageSharingMode, VK_SHARING_MODE_EXCLUSIVE);
}

TEST(SwapchainInfo, ConcurrentAcrossTwoFamilies) {
    const vkt::SwapchainInfo s =
        vkt::swapchainInfo({.graphicsFamily = 0, .presentFamily = 2}, invented(VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR));
    EXPECT_EQ(s.info.imageSharingMode, VK_SHARING_MODE_CONCURRENT);
    EXPECT_EQ(s.info.queueFamilyIndexCount, 2u);
    EXPECT_EQ(s.families[1], 2u);
}
