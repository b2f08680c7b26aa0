// Device scoring and queue choice on made-up devices: no GPU needed.
#include "device_scoring.hpp"
#include "error.hpp"

#include <gtest/gtest.h>

namespace {

using vkt::Feature;

constexpr VkQueueFlags G = VK_QUEUE_GRAPHICS_BIT, C = VK_QUEUE_COMPUTE_BIT, T = VK_QUEUE_TRANSFER_BIT;

vkt::PhysicalDeviceInfo makeDevice(std::string name, VkPhysicalDeviceType type,
                                   std::vector<vkt::QueueFamilyInfo> families, uint64_t localGiB = 8) {
    vkt::PhysicalDeviceInfo d;
    d.name = std::move(name);
    d.type = type;
    d.apiVersion = VK_API_VERSION_1_3;
    d.queueFamilies = std::move(families);
    d.memoryHeaps = {{localGiB << 30, VK_MEMORY_HEAP_DEVICE_LOCAL_BIT}};
    d.features.fill(true);
    d.extensions = {"VK_KHR_swapchain"};
    return d;
}

vkt::QueueFamilyInfo family(VkQueueFlags flags, bool present = false) {
    return {flags, 1, 64, present};
}

const vkt::DeviceRequirements kHeadless{.requiredFeatures = {Feature::Synchronization2}};
const vkt::DeviceRequirements kWindowed{
    .extensions = {"VK_KHR_swapchain"}, .requiredFeatures = {Feature::Synchronization2}, .needPresent = true};

TEST(Scoring, LavapipeLikeDeviceIsSuitableHeadless) {
    const auto cpu = makeDevice("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU, {family(G | C | T)}, 0);
    const auto s = vkt::scoreDevice(cpu, kHeadless);
    EXPECT_TRUE(s.suitable);
    EXPECT_TRUE(s.rejections.empty());
    const auto q = vkt::chooseQueues(cpu, false);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->graphics, 0u);
    EXPECT_FALSE(q->compute); // one family: no dedicated compute
    EXPECT_FALSE(q->transfer);
    EXPECT_FALSE(q->present); // no surface
}

TEST(Scoring, HeadlessNeedsNoPresentNoAnisotropyNoGeometryShader) {
    auto d = makeDevice("minimal", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, {family(G | C | T)});
    d.features.fill(false);
    d.features[static_cast<size_t>(Feature::Synchronization2)] = true;
    d.extensions.clear();
    EXPECT_TRUE(vkt::scoreDevice(d, kHeadless).suitable);
}

TEST(Scoring, RejectionsNameEveryReason) {
    auto d = makeDevice("old", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {family(C | T)});
    d.apiVersion = VK_API_VERSION_1_1;
    d.extensions.clear();
    d.features[static_cast<size_t>(Feature::Synchronization2)] = false;
    const auto s = vkt::scoreDevice(d, kWindowed);
    EXPECT_FALSE(s.suitable);
    ASSERT_EQ(s.rejections.size(), 4u);
    EXPECT_EQ(s.rejections[0], "supports Vulkan 1.1, needs 1.3");
    EXPECT_EQ(s.rejections[1], "lacks the device extension VK_KHR_swapchain");
    EXPECT_EQ(s.rejections[2], "lacks the feature synchronization2");
    EXPECT_EQ(s.rejections[3], "has no graphics queue family");
}

TEST(Scoring, WindowNeedsAPresentingFamily) {
    const auto d = makeDevice("nopresent", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {family(G | C | T, false)});
    const auto s = vkt::scoreDevice(d, kWindowed);
    EXPECT_FALSE(s.suitable);
    ASSERT_EQ(s.rejections.size(), 1u);
    EXPECT_EQ(s.rejections[0], "no queue family can present to the window surface");
    EXPECT_TRUE(vkt::scoreDevice(d, kHeadless).suitable);
}

TEST(Scoring, DiscreteBeatsIntegratedBeatsCpu) {
    const auto discrete = makeDevice("d", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {family(G | C | T)});
    const auto integrated = makeDevice("i", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, {family(G | C | T)});
    const auto cpu = makeDevice("c", VK_PHYSICAL_DEVICE_TYPE_CPU, {family(G | C | T)});
    const std::vector<vkt::PhysicalDeviceInfo> devices = {cpu, integrated, discrete};
    std::vector<vkt::DeviceScore> scores;
    for (const auto& d : devices) scores.push_back(vkt::scoreDevice(d, kHeadless));
    EXPECT_GT(scores[2].score, scores[1].score);
    EXPECT_GT(scores[1].score, scores[0].score);
    EXPECT_EQ(vkt::chooseDevice(devices, scores, std::nullopt), 2u);
    EXPECT_EQ(vkt::chooseDevice(devices, scores, 0u), 0u); // --device overrides the score
}

TEST(Scoring, UnsuitableBestTypeLosesToSuitableCpu) {
    auto discrete = makeDevice("d", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {family(G | C | T)});
    discrete.apiVersion = VK_API_VERSION_1_2;
    const auto cpu = makeDevice("c", VK_PHYSICAL_DEVICE_TYPE_CPU, {family(G | C | T)});
    const std::vector<vkt::PhysicalDeviceInfo> devices = {discrete, cpu};
    const std::vector<vkt::DeviceScore> scores = {vkt::scoreDevice(discrete, kHeadless),
                                                  vkt::scoreDevice(cpu, kHeadless)};
    EXPECT_EQ(vkt::chooseDevice(devices, scores, std::nullopt), 1u);
    try {
        vkt::chooseDevice(devices, scores, 0u);
        FAIL() << "an unsuitable --device must be refused";
    } catch (const vkt::Error& e) {
        EXPECT_NE(std::string(e.what()).find("supports Vulkan 1.2, needs 1.3"), std::string::npos) << e.what();
    }
    EXPECT_THROW(vkt::chooseDevice(devices, scores, 7u), vkt::Error);
}

TEST(Scoring, NoSuitableDeviceListsEachReason) {
    auto a = makeDevice("alpha", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {family(C)});
    const std::vector<vkt::PhysicalDeviceInfo> devices = {a};
    const std::vector<vkt::DeviceScore> scores = {vkt::scoreDevice(a, kHeadless)};
    try {
        vkt::chooseDevice(devices, scores, std::nullopt);
        FAIL();
    } catch (const vkt::Error& e) {
        EXPECT_NE(std::string(e.what()).find("alpha: has no graphics queue family"), std::string::npos) << e.what();
    }
    EXPECT_THROW(vkt::chooseDevice({}, {}, std::nullopt), vkt::Error);
}

TEST(Queues, DedicatedFamiliesAreFoundAndTheBestGraphicsIsKept) {
    // Like a discrete GPU: family 0 graphics+compute+transfer, 1 compute+transfer, 2 transfer only,
    // 3 graphics without compute (a worse graphics family listed last must not win).
    const auto d = makeDevice("gpu", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU,
                              {family(G | C | T, true), family(C | T), family(T), family(G | T, true)});
    const auto q = vkt::chooseQueues(d, true);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->graphics, 0u);
    EXPECT_EQ(*q->present, 0u);
    EXPECT_EQ(*q->compute, 1u);
    EXPECT_EQ(*q->transfer, 2u);
    const auto s = vkt::scoreDevice(d, kWindowed);
    EXPECT_TRUE(s.suitable);
}

TEST(Queues, GraphicsFamilyThatPresentsIsPreferred) {
    const auto d =
        makeDevice("gpu", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {family(G | C | T, false), family(G | C | T, true)});
    const auto q = vkt::chooseQueues(d, true);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->graphics, 1u);
    EXPECT_EQ(*q->present, 1u);
}

TEST(Queues, SeparatePresentFamily) {
    const auto d = makeDevice("gpu", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {family(G | C | T, false), family(T, true)});
    const auto q = vkt::chooseQueues(d, true);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->graphics, 0u);
    EXPECT_EQ(*q->present, 1u);
}

TEST(Queues, EmptyFamiliesAreIgnored) {
    auto d = makeDevice("gpu", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {family(G | C | T), family(C)});
    d.queueFamilies[1].queueCount = 0;
    const auto q = vkt::chooseQueues(d, false);
    ASSERT_TRUE(q);
    EXPECT_FALSE(q->compute);
}

} // namespace
