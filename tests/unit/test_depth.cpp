// Depth format fallbacks and the depth each projection gives, computed independently.
#include "depth.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

double depthOf(const glm::mat4& m, double z) { // z: distance in front of the camera
    const glm::vec4 clip = m * glm::vec4(0.0f, 0.0f, static_cast<float>(-z), 1.0f);
    return double(clip.z) / double(clip.w);
}

TEST(Depth, FormatFallbacks) {
    const std::vector<VkFormat> order = {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D32_SFLOAT_S8_UINT,
                                         VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM};
    EXPECT_EQ(vkt::chooseDepthFormat(order, [](VkFormat) { return true; }), VK_FORMAT_D32_SFLOAT);
    EXPECT_EQ(vkt::chooseDepthFormat(
                  order, [](VkFormat f) { return f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D16_UNORM; }),
              VK_FORMAT_D24_UNORM_S8_UINT);
    EXPECT_EQ(vkt::chooseDepthFormat(order, [](VkFormat f) { return f == VK_FORMAT_D16_UNORM; }), VK_FORMAT_D16_UNORM);
    EXPECT_EQ(vkt::chooseDepthFormat(order, [](VkFormat) { return false; }), VK_FORMAT_UNDEFINED);
}

TEST(Depth, StandardMapsNearToZeroAndFarToOne) {
    const glm::mat4 m = vkt::perspectiveDepth(1.0f, 1.5f, 0.1f, 100.0f, false);
    EXPECT_NEAR(depthOf(m, 0.1), 0.0, 1e-6);
    EXPECT_NEAR(depthOf(m, 100.0), 1.0, 1e-6);
    EXPECT_NEAR(depthOf(m, 1.0), 100.0 / 99.9 * (1 - 0.1 / 1.0), 1e-6); // f/(f-n) * (1 - n/z)
    EXPECT_LT(depthOf(m, 5.0), depthOf(m, 6.0));                        // nearer is smaller: LESS wins
}

TEST(Depth, ReverseMapsNearToOneAndFarToZero) {
    const glm::mat4 m = vkt::perspectiveDepth(1.0f, 1.5f, 0.1f, 100.0f, true);
    EXPECT_NEAR(depthOf(m, 0.1), 1.0, 1e-6);
    EXPECT_NEAR(depthOf(m, 100.0), 0.0, 1e-6);
    EXPECT_GT(depthOf(m, 5.0), depthOf(m, 6.0)); // nearer is larger: GREATER wins
}

TEST(Depth, ReverseInfiniteIsNearOverZ) {
    const glm::mat4 m = vkt::perspectiveDepth(1.0f, 1.5f, 0.1f, 0.0f, true);
    for (double z : {0.1, 1.0, 10.0, 1e4, 1e7}) EXPECT_NEAR(depthOf(m, z), 0.1 / z, 1e-6 * 0.1 / z + 1e-12) << z;
}

TEST(Depth, YPointsUpOnScreen) {
    const glm::mat4 m = vkt::perspectiveDepth(1.0f, 1.0f, 0.1f, 100.0f, true);
    const glm::vec4 clip = m * glm::vec4(0.0f, 1.0f, -5.0f, 1.0f);
    EXPECT_LT(clip.y / clip.w, 0.0f); // world up lands in the top half: Vulkan's NDC y < 0
}

TEST(Depth, ModesPairClearAndCompare) {
    EXPECT_EQ(vkt::DepthMode{false}.clearValue(), 1.0f);
    EXPECT_EQ(vkt::DepthMode{false}.compare(), VK_COMPARE_OP_LESS);
    EXPECT_EQ(vkt::DepthMode{true}.clearValue(), 0.0f);
    EXPECT_EQ(vkt::DepthMode{true}.compare(), VK_COMPARE_OP_GREATER);
}

} // namespace
