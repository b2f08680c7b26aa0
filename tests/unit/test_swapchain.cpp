// Chapter 03's surface choices, on made-up surface capabilities.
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
