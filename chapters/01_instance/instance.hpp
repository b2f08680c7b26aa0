// Chapter 01's concept: the instance, its layers and extensions, and validation that reports.
#pragma once

#include "options.hpp"
#include "owner.hpp"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace vkt {

inline constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

struct InstanceConfig {
    std::string appName;
    ValidationMode validation = ValidationMode::On;
    std::vector<std::string> extensions; // required, e.g. the window system's surface extensions
};

// Destroys a debug messenger through the function the instance exports (an extension's
// function is not a symbol of the loader library).
void destroyDebugMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger,
                           const VkAllocationCallbacks* allocator);

//> instance-owner
// The instance (its Owner base: `instance.handle` is the VkInstance) and its debug messenger,
// destroyed messenger first (members go before bases), then the instance. Movable, but not
// move-assigned: a defaulted assignment would destroy the old instance before its messenger.
class Instance : public Owner<std::nullptr_t, VkInstance, vkDestroyInstance> {
  public:
    Instance() = default;
    Instance(Instance&&) noexcept = default;
    Instance& operator=(Instance&&) = delete;

    Owner<VkInstance, VkDebugUtilsMessengerEXT, destroyDebugMessenger> messenger;
    uint32_t apiVersion = 0;        // the version the instance was created for
    bool validationEnabled = false; // the layer is loaded and the messenger reports
    std::vector<std::string> enabledLayers;
    std::vector<std::string> enabledExtensions;
};
//< instance-owner

// Creates the instance. With validation on or strict it loads the Khronos layer with
// synchronization validation and a messenger that prints and counts warnings and errors.
// A missing layer is a warning under `on` and an error (vkt::Error) under `strict`.
Instance createInstance(const InstanceConfig& config);

uint32_t loaderVersion();
std::vector<VkLayerProperties> availableLayers();
std::vector<VkExtensionProperties> availableInstanceExtensions(const char* layerName = nullptr);

// The create info of the messenger used for the instance and, chained, during vkCreateInstance.
VkDebugUtilsMessengerCreateInfoEXT messengerCreateInfo();

} // namespace vkt
