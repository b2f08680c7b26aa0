// Chapter 02's decision logic, on plain structs: which physical device and which queue families.
//
// Nothing here calls Vulkan, so the unit tests feed it made-up devices (a discrete GPU without
// present support, a 1.1 device, a GPU with dedicated transfer queues, ...) and check the choice.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vkt {

// The device features the chapters ask for, by name; chapter 02's report lists each as the device
// offers it, and a chapter asks for the ones it uses (its page says which).
enum class Feature : uint32_t {
    SamplerAnisotropy,       // anisotropic texture filtering
    SampleRateShading,       // running the fragment shader per sample (sample shading)
    ShaderFloat16,           // 16-bit floats in shaders
    Synchronization2,        // vkCmdPipelineBarrier2, vkQueueSubmit2: the barriers and submissions
    PipelineStatisticsQuery, // counting what a pipeline did (fragment shader invocations)
    DynamicRendering,        // rendering without a render pass object (dynamic rendering)
    Count
};
inline constexpr size_t kFeatureCount = static_cast<size_t>(Feature::Count);
const char* featureName(Feature feature);
using FeatureSet = std::array<bool, kFeatureCount>;

struct QueueFamilyInfo {
    VkQueueFlags flags = 0;
    uint32_t queueCount = 0;
    uint32_t timestampValidBits = 0;
    bool canPresent = false; // to the surface that was given; false when there is none
};

struct PhysicalDeviceInfo {
    uint32_t index = 0;
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t apiVersion = 0;
    uint32_t driverVersion = 0;
    uint32_t vendorID = 0;
    uint32_t deviceID = 0;
    std::string driverName; // from VkPhysicalDeviceDriverProperties, when the device has 1.2
    std::string driverInfo;
    FeatureSet features{};
    VkPhysicalDeviceLimits limits{}; // as the device reports them
    std::vector<QueueFamilyInfo> queueFamilies;
    std::vector<VkMemoryHeap> memoryHeaps;
    std::vector<VkMemoryType> memoryTypes;
    std::vector<std::string> extensions;
};

struct DeviceRequirements {
    uint32_t minApiVersion = VK_API_VERSION_1_3;
    std::vector<std::string> extensions;   // device extensions that must exist
    std::vector<Feature> requiredFeatures; // the device is rejected without them
    std::vector<Feature> optionalFeatures; // enabled when supported, never a reason to reject
    bool needPresent = false;              // a window is used: some family must present
};

//> queue-choice
// Graphics is always needed. Compute and transfer name a *dedicated* family (one without
// graphics) when the device has one, for async compute and DMA uploads; empty means "use the
// graphics queue", which supports both. Present is the graphics family whenever it can present.
struct QueueChoice {
    uint32_t graphics = 0;
    std::optional<uint32_t> present;
    std::optional<uint32_t> compute;
    std::optional<uint32_t> transfer;
};
//< queue-choice

std::optional<QueueChoice> chooseQueues(const PhysicalDeviceInfo& device, bool needPresent);

struct DeviceScore {
    bool suitable = false;
    int score = 0;
    std::vector<std::string> rejections; // why it cannot be used; empty when suitable
    std::vector<std::string> points;     // what the score is made of
};

DeviceScore scoreDevice(const PhysicalDeviceInfo& device, const DeviceRequirements& requirements);

// The index into `devices` to use: `requested` when given (vkt::Error if out of range or
// unsuitable), else the suitable device with the highest score, ties to the lower index.
// vkt::Error listing every device and its reasons when none is suitable.
size_t chooseDevice(const std::vector<PhysicalDeviceInfo>& devices, const std::vector<DeviceScore>& scores,
                    std::optional<uint32_t> requested);

} // namespace vkt
