#include "check.hpp"

#include <filesystem>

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

void throwVkError(VkResult result, const char* callText, const char* file, int line) {
    const std::string where = std::filesystem::path(file).filename().string() + ":" + std::to_string(line);
    throw Error(std::string(callText) + " failed with " + resultName(result) + " (" + where + ")");
}

} // namespace vkt
