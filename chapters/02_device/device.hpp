// Chapter 02's concept: physical devices described and chosen, the logical device and its queues.
#pragma once

#include "device_scoring.hpp"
#include "owner.hpp"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace vkt {

// The four feature structs of Vulkan 1.0-1.3 linked through pNext. One builder serves both the
// query (what the device has) and the creation (what we turn on). Not copyable: it points into itself.
class FeatureChain {
  public:
    explicit FeatureChain(uint32_t deviceApiVersion);
    FeatureChain(const FeatureChain&) = delete;
    FeatureChain& operator=(const FeatureChain&) = delete;

    // The member that holds `feature`, or nullptr where the device's version lacks its struct.
    VkBool32* field(Feature feature);
    VkPhysicalDeviceFeatures2* head() { return &core_; }

  private:
    VkPhysicalDeviceFeatures2 core_{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    VkPhysicalDeviceVulkan11Features v11_{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
    VkPhysicalDeviceVulkan12Features v12_{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features v13_{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
};

std::vector<VkPhysicalDevice> enumeratePhysicalDevices(VkInstance instance);

// Everything chapter 02 prints and scoreDevice decides on. `surface` may be VK_NULL_HANDLE.
PhysicalDeviceInfo describePhysicalDevice(VkPhysicalDevice device, uint32_t index, VkSurfaceKHR surface);

// The logical device (its Owner base: `device.handle` is the VkDevice, waited for and destroyed
// when the Device goes) with what was chosen for it. Move-only.
class Device : public Owner<std::nullptr_t, VkDevice, vkDestroyDevice> {
  public:
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    PhysicalDeviceInfo info;
    QueueChoice families; // the family indices chosen by chooseQueues
    VkQueue graphics = VK_NULL_HANDLE;
    VkQueue present = VK_NULL_HANDLE;  // VK_NULL_HANDLE headless
    VkQueue compute = VK_NULL_HANDLE;  // the dedicated compute queue, else the graphics queue
    VkQueue transfer = VK_NULL_HANDLE; // the dedicated transfer queue, else the graphics queue
    FeatureSet enabled{};              // the features that were turned on
    std::vector<std::string> enabledExtensions;

    bool has(Feature f) const { return enabled[static_cast<size_t>(f)]; }
    uint32_t computeFamily() const { return families.compute.value_or(families.graphics); }
    uint32_t transferFamily() const { return families.transfer.value_or(families.graphics); }
};

// Creates the logical device: one queue from each distinct chosen family, the required features
// plus the optional ones the device supports, and the required extensions.
Device createDevice(VkPhysicalDevice physical, const PhysicalDeviceInfo& info, const DeviceRequirements& requirements,
                    const QueueChoice& queues);

// Enumerate, describe, score, choose (`requested` or the best), create: what chapters 03+ call.
Device selectAndCreateDevice(VkInstance instance, VkSurfaceKHR surface, const DeviceRequirements& requirements,
                             std::optional<uint32_t> requested);

} // namespace vkt
