// Support: Vulkan's codes and flags as text, for messages and for chapter 02's report.
//
// support: safe to skip on a first read.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace vkt {

std::string resultName(VkResult result);     // "VK_ERROR_OUT_OF_DATE_KHR"
std::string versionString(uint32_t version); // "1.3.239"
const char* deviceTypeName(VkPhysicalDeviceType type);
std::string driverVersionString(uint32_t vendorID, uint32_t driverVersion); // NVIDIA packs its own way
std::string queueFlagsString(VkQueueFlags flags);                           // "graphics|compute|transfer"
std::string memoryPropertyString(VkMemoryPropertyFlags flags);              // "device-local|host-visible"
std::string sampleCountsString(VkSampleCountFlags counts);                  // "1,4"
// --present-mode: fifo | mailbox | immediate (a UsageError otherwise), and a mode's name.
VkPresentModeKHR parsePresentMode(const std::string& name);
const char* presentModeName(VkPresentModeKHR mode);

} // namespace vkt
