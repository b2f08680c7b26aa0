// support: safe to skip on a first read. Vulkan's codes and flags as text (vk_text.hpp).
#include "vk_text.hpp"

#include "error.hpp"
#include "untrusted.hpp"

#include <initializer_list>
#include <utility>

namespace vkt {

std::string resultName(VkResult result) {
    switch (result) {
#define VKT_RESULT_CASE(name)                                                                                          \
    case name: return #name;
        VKT_RESULT_CASE(VK_SUCCESS)
        VKT_RESULT_CASE(VK_NOT_READY)
        VKT_RESULT_CASE(VK_TIMEOUT)
        VKT_RESULT_CASE(VK_EVENT_SET)
        VKT_RESULT_CASE(VK_EVENT_RESET)
        VKT_RESULT_CASE(VK_INCOMPLETE)
        VKT_RESULT_CASE(VK_SUBOPTIMAL_KHR)
        VKT_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        VKT_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        VKT_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
        VKT_RESULT_CASE(VK_ERROR_DEVICE_LOST)
        VKT_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        VKT_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        VKT_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        VKT_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        VKT_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        VKT_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        VKT_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        VKT_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
        VKT_RESULT_CASE(VK_ERROR_UNKNOWN)
        VKT_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        VKT_RESULT_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        VKT_RESULT_CASE(VK_ERROR_FRAGMENTATION)
        VKT_RESULT_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        VKT_RESULT_CASE(VK_PIPELINE_COMPILE_REQUIRED)
        VKT_RESULT_CASE(VK_ERROR_SURFACE_LOST_KHR)
        VKT_RESULT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        VKT_RESULT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
        VKT_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
        VKT_RESULT_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
        VKT_RESULT_CASE(VK_ERROR_INVALID_SHADER_NV)
#undef VKT_RESULT_CASE
    default: return "VkResult(" + std::to_string(static_cast<int>(result)) + ")";
    }
}

std::string versionString(uint32_t version) {
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) + "." +
           std::to_string(VK_API_VERSION_PATCH(version));
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
    }
}

std::string driverVersionString(uint32_t vendorID, uint32_t v) {
    if (vendorID == 0x10DE) // NVIDIA packs 10.8.8.6 bits
        return std::to_string(v >> 22) + "." + std::to_string((v >> 14) & 0xff) + "." + std::to_string((v >> 6) & 0xff);
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

namespace {
std::string flagNames(uint32_t flags, std::initializer_list<std::pair<uint32_t, const char*>> names) {
    std::string text;
    for (const auto& [bit, name] : names)
        if (flags & bit) text += (text.empty() ? "" : "|") + std::string(name);
    return text.empty() ? "none" : text;
}
} // namespace

std::string queueFlagsString(VkQueueFlags flags) {
    return flagNames(flags, {{VK_QUEUE_GRAPHICS_BIT, "graphics"},
                             {VK_QUEUE_COMPUTE_BIT, "compute"},
                             {VK_QUEUE_TRANSFER_BIT, "transfer"},
                             {VK_QUEUE_SPARSE_BINDING_BIT, "sparse"},
                             {VK_QUEUE_PROTECTED_BIT, "protected"},
                             {0x20 /* VIDEO_DECODE */, "video-decode"},
                             {0x40 /* VIDEO_ENCODE */, "video-encode"}});
}

std::string memoryPropertyString(VkMemoryPropertyFlags flags) {
    return flagNames(flags, {{VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "device-local"},
                             {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, "host-visible"},
                             {VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, "host-coherent"},
                             {VK_MEMORY_PROPERTY_HOST_CACHED_BIT, "host-cached"},
                             {VK_MEMORY_PROPERTY_LAZILY_ALLOCATED_BIT, "lazily-allocated"},
                             {VK_MEMORY_PROPERTY_PROTECTED_BIT, "protected"}});
}

std::string sampleCountsString(VkSampleCountFlags counts) {
    std::string text;
    for (uint32_t n = 1; n <= 64; n *= 2)
        if (counts & n) text += (text.empty() ? "" : ",") + std::to_string(n);
    return text.empty() ? "none" : text;
}

VkPresentModeKHR parsePresentMode(const std::string& name) {
    if (name == "fifo") return VK_PRESENT_MODE_FIFO_KHR;
    if (name == "mailbox") return VK_PRESENT_MODE_MAILBOX_KHR;
    if (name == "immediate") return VK_PRESENT_MODE_IMMEDIATE_KHR;
    throw UsageError("--present-mode expects fifo, mailbox or immediate, got " + quote(name, 120, '\''));
}

const char* presentModeName(VkPresentModeKHR mode) {
    switch (mode) {
    case VK_PRESENT_MODE_FIFO_KHR: return "fifo";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox";
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "fifo-relaxed";
    default: return "other";
    }
}

} // namespace vkt
