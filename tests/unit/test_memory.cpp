// Memory type choice on made-up memory properties: lavapipe has one type, real GPUs have many.
#include "barriers.hpp"
#include "error.hpp"
#include "memory.hpp"

#include <gtest/gtest.h>

namespace {

constexpr VkMemoryPropertyFlags kLocal = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                                kVisible = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                                kCoherent = VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                kCached = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;

// Like a discrete GPU: 0 device-local, 1 host-visible|coherent, 2 host-visible|coherent|cached,
// 3 device-local|host-visible|coherent (the small BAR window).
VkPhysicalDeviceMemoryProperties discrete() {
    VkPhysicalDeviceMemoryProperties p{};
    p.memoryTypeCount = 4;
    p.memoryTypes[0] = {kLocal, 0};
    p.memoryTypes[1] = {kVisible | kCoherent, 1};
    p.memoryTypes[2] = {kVisible | kCoherent | kCached, 1};
    p.memoryTypes[3] = {kLocal | kVisible | kCoherent, 0};
    p.memoryHeapCount = 2;
    return p;
}

TEST(Memory, FirstAllowedTypeWithAllPropertiesWins) {
    const auto p = discrete();
    EXPECT_EQ(*vkt::findMemoryType(p, 0xF, kLocal), 0u);
    EXPECT_EQ(*vkt::findMemoryType(p, 0xF, kVisible | kCoherent), 1u);
    EXPECT_EQ(*vkt::findMemoryType(p, 0xF, kVisible | kCached), 2u);
    EXPECT_EQ(*vkt::findMemoryType(p, 0xF, kLocal | kVisible), 3u);
}

TEST(Memory, TheRequirementsMaskIsHonoured) {
    const auto p = discrete();
    EXPECT_EQ(*vkt::findMemoryType(p, 0b1010, kVisible), 1u); // type 0 has the flags but is not allowed
    EXPECT_EQ(*vkt::findMemoryType(p, 0b1000, kLocal), 3u);
    EXPECT_FALSE(vkt::findMemoryType(p, 0b0001, kVisible));
    EXPECT_FALSE(vkt::findMemoryType(p, 0, 0));
}

TEST(Memory, LavapipeHasOneTypeForEverything) {
    VkPhysicalDeviceMemoryProperties p{};
    p.memoryTypeCount = 1;
    p.memoryTypes[0] = {kLocal | kVisible | kCoherent | kCached, 0};
    EXPECT_EQ(*vkt::findMemoryType(p, 1, kLocal), 0u);
    EXPECT_EQ(*vkt::findMemoryType(p, 1, kVisible | kCoherent), 0u);
}

TEST(Memory, NothingFitsIsAClearError) {
    const auto p = discrete();
    try {
        vkt::chooseMemoryType(p, 0b0110, kLocal, "vertex buffer");
        FAIL() << "no allowed type is device-local";
    } catch (const vkt::Error& e) {
        const std::string text = e.what();
        EXPECT_NE(text.find("no memory type for the vertex buffer is device-local"), std::string::npos) << text;
        EXPECT_NE(text.find("1 (host-visible|host-coherent)"), std::string::npos) << text;
        EXPECT_NE(text.find("2 (host-visible|host-coherent|host-cached)"), std::string::npos) << text;
    }
    EXPECT_EQ(vkt::chooseMemoryType(p, 0xF, kLocal, "image"), 0u);
}

} // namespace
