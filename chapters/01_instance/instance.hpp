// Chapter 01's concept: the instance, its layers and extensions, and validation that reports.
#pragma once

#include "options.hpp"

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

namespace vkt {

inline constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

struct InstanceConfig {
    std::string appName;
    ValidationMode validation = ValidationMode::On;
    std::vector<std::string> extensions; // required, e.g. the window system's surface extensions
};

// Where the debug messenger delivers messages (instance.cpp). The layer keeps the pointer it was
// given at vkCreateInstance and uses it again during vkDestroyInstance (the messenger object
// uses it in between), so it lives on the heap, owned by the Instance: moving the Instance moves
// the owner, never the sink itself.
struct MessageSink;

// Owns a VkInstance, its debug messenger and their message sink. Move-only; destroys the
// messenger, then the instance, then the sink.
class Instance {
  public:
    Instance();
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;
    Instance(Instance&& other) noexcept;
    Instance& operator=(Instance&& other) noexcept;
    ~Instance();

    VkInstance handle = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    uint32_t apiVersion = 0;        // the version the instance was created for
    bool validationEnabled = false; // the layer is loaded and the messenger reports
    std::vector<std::string> enabledLayers;
    std::vector<std::string> enabledExtensions;

  private:
    friend Instance createInstance(const InstanceConfig& config);
    void reset();
    std::unique_ptr<MessageSink> sink_; // outlives handle: reset() destroys the instance first
};

// Creates the instance. With validation on or strict it loads the Khronos layer with
// synchronization validation and a messenger that prints and counts warnings and errors.
// A missing layer is a warning under `on` and an error (vkt::Error) under `strict`.
Instance createInstance(const InstanceConfig& config);

uint32_t loaderVersion();
std::vector<VkLayerProperties> availableLayers();
std::vector<VkExtensionProperties> availableInstanceExtensions(const char* layerName = nullptr);
std::string versionString(uint32_t version); // "1.3.239"

// The create info of the messenger used for the instance and, chained, during vkCreateInstance.
VkDebugUtilsMessengerCreateInfoEXT messengerCreateInfo();

} // namespace vkt
