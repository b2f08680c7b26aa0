#include "instance.hpp"

#include "app.hpp"
#include "check.hpp"
#include "enumerate.hpp"
#include "untrusted.hpp"
#include "validation_messages.hpp"
#include "vk_text.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <utility>

namespace vkt {

namespace {

bool contains(const std::vector<VkExtensionProperties>& list, const std::string& name) {
    return std::any_of(list.begin(), list.end(),
                       [&](const VkExtensionProperties& e) { return name == e.extensionName; });
}

//> debug-callback
// It never aborts: the chapter goes on and runChapter decides the exit code (3 under strict)
// once everything is torn down.
VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT types,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
    // The loader names its messages "Loader Message"; the validation layer's carry a VUID or its
    // own names.
    const bool fromLoader = data->pMessageIdName && std::strcmp(data->pMessageIdName, "Loader Message") == 0;
    try { // no exception may unwind into the layer and the loader that called us
        // Printed and counted (or, while the instance is being created, held back) by the
        // harness's message counting: what lets --validation strict fail a run (exit code 3).
        deliverValidationMessage(severity,
                                 (types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT)    ? "validation"
                                 : (types & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) ? "performance"
                                 : fromLoader                                                ? "loader"
                                                                                             : "general",
                                 data->pMessage ? data->pMessage : "(no message)");
    } catch (...) { // out of memory to copy or print it: the message still counts
        countLostValidationMessage(fromLoader ? "loader" : "general");
    }
    return VK_FALSE; // never make the call itself fail
}
//< debug-callback

} // namespace

//> messenger-info
VkDebugUtilsMessengerCreateInfoEXT messengerCreateInfo() {
    // Verbose and info severities are left out: they describe normal operation and drown the rest.
    return VkDebugUtilsMessengerCreateInfoEXT{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = debugCallback,
    };
}
//< messenger-info

uint32_t loaderVersion() {
    uint32_t version = VK_API_VERSION_1_0; // a 1.0 loader has no vkEnumerateInstanceVersion
    auto enumerate = reinterpret_cast<PFN_vkEnumerateInstanceVersion>(
        vkGetInstanceProcAddr(VK_NULL_HANDLE, "vkEnumerateInstanceVersion"));
    if (enumerate) VK_CHECK(enumerate(&version));
    return version;
}

std::vector<VkLayerProperties> availableLayers() {
    return enumerate<VkLayerProperties>("vkEnumerateInstanceLayerProperties", vkEnumerateInstanceLayerProperties);
}

std::vector<VkExtensionProperties> availableInstanceExtensions(const char* layerName) {
    return enumerate<VkExtensionProperties>(
        "vkEnumerateInstanceExtensionProperties",
        [&](uint32_t* n, VkExtensionProperties* p) { return vkEnumerateInstanceExtensionProperties(layerName, n, p); });
}

Instance createInstance(const InstanceConfig& config) {
    Instance instance;
    const std::vector<VkExtensionProperties> available = availableInstanceExtensions();
    for (const std::string& name : config.extensions) {
        if (!contains(available, name)) throw Error("required instance extension " + name + " is not available");
        instance.enabledExtensions.push_back(name);
    }

    // Validation: the layer, debug utils for the messenger, validation features for sync checks.
    bool useValidation = config.validation != ValidationMode::Off;
    bool syncValidation = false;
    if (useValidation) {
        const auto layers = availableLayers();
        const bool haveLayer = std::any_of(layers.begin(), layers.end(), [](const VkLayerProperties& l) {
            return std::strcmp(l.layerName, kValidationLayer) == 0;
        });
        const bool haveDebugUtils = contains(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        if (!haveLayer || !haveDebugUtils) {
            const std::string missing = !haveLayer
                                            ? std::string("the validation layer ") + kValidationLayer +
                                                  " is not installed (Debian: vulkan-validationlayers)"
                                            : std::string("the instance extension VK_EXT_debug_utils is missing");
            if (config.validation == ValidationMode::Strict) throw Error(missing + "; --validation strict needs it");
            std::fprintf(stderr, "warning: %s; running without validation\n", missing.c_str());
            useValidation = false;
        } else {
            instance.enabledLayers.push_back(kValidationLayer);
            instance.enabledExtensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
            if (contains(availableInstanceExtensions(kValidationLayer), VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
                instance.enabledExtensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
                syncValidation = true;
            } else if (config.validation == ValidationMode::Strict) {
                throw Error(
                    "the validation layer lacks VK_EXT_validation_features; synchronization validation is unavailable");
            }
        }
    }
    // Portability drivers (MoltenVK) are only listed when the application says it can handle them.
    VkInstanceCreateFlags flags = 0;
    if (contains(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
        instance.enabledExtensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
        flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
    }

    const uint32_t loader = loaderVersion();
    if (loader < VK_API_VERSION_1_3)
        throw Error("the Vulkan loader is version " + versionString(loader) + "; these chapters need 1.3");
    instance.apiVersion = VK_API_VERSION_1_3;

    //> app-info
    const VkApplicationInfo appInfo{
        .sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
        .pApplicationName = config.appName.c_str(),
        .applicationVersion = VK_MAKE_API_VERSION(0, 1, 0, 0),
        .pEngineName = "vkt",
        .engineVersion = VK_MAKE_API_VERSION(0, 1, 0, 0),
        .apiVersion = instance.apiVersion,
    };
    //< app-info

    // Chained into vkCreateInstance, the messenger also reports on instance creation and
    // destruction. It needs no user data: where messages go is the process's (the harness's).
    //> instance-chain
    const VkDebugUtilsMessengerCreateInfoEXT messengerInfo = messengerCreateInfo();
    const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    const VkValidationFeaturesEXT validationFeatures{
        .sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
        .pNext = &messengerInfo,
        .enabledValidationFeatureCount = 1,
        .pEnabledValidationFeatures = enables,
    };
    const void* next = nullptr;
    if (useValidation) next = syncValidation ? static_cast<const void*>(&validationFeatures) : &messengerInfo;
    //< instance-chain

    std::vector<const char*> layerNames, extensionNames;
    for (const auto& l : instance.enabledLayers) layerNames.push_back(l.c_str());
    for (const auto& e : instance.enabledExtensions) extensionNames.push_back(e.c_str());
    //> instance-create-info
    const VkInstanceCreateInfo createInfo{
        .sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
        .pNext = next,
        .flags = flags,
        .pApplicationInfo = &appInfo,
        .enabledLayerCount = static_cast<uint32_t>(layerNames.size()),
        .ppEnabledLayerNames = layerNames.data(),
        .enabledExtensionCount = static_cast<uint32_t>(extensionNames.size()),
        .ppEnabledExtensionNames = extensionNames.data(),
    };
    holdValidationMessages(); // until creation has succeeded or failed
    const VkResult result = vkCreateInstance(&createInfo, nullptr, &instance.handle);
    //< instance-create-info

    if (result == VK_ERROR_INCOMPATIBLE_DRIVER) {
        const std::string first = dropValidationMessages(); // the loader's first word on it, if any
        throw Error("no Vulkan driver found: vkCreateInstance returned VK_ERROR_INCOMPATIBLE_DRIVER (install "
                    "mesa-vulkan-drivers or a GPU driver; check VK_DRIVER_FILES and VK_ICD_FILENAMES)" +
                    (first.empty() ? "" : "; the loader said: " + printable(first, 4000, false)));
    }
    releaseValidationMessages(); // from now on messages are printed as they arrive
    VK_CHECK(result);

    //> create-messenger
    if (useValidation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance.handle, "vkCreateDebugUtilsMessengerEXT"));
        if (!create)
            throw Error("vkCreateDebugUtilsMessengerEXT is not exported although VK_EXT_debug_utils is enabled");
        instance.messenger = decltype(instance.messenger)(instance.handle);
        VK_CHECK(create(instance.handle, &messengerInfo, nullptr, &instance.messenger.handle));
        instance.validationEnabled = true;
    }
    //< create-messenger

    return instance;
}

void destroyDebugMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger,
                           const VkAllocationCallbacks* allocator) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance, messenger, allocator);
}

} // namespace vkt
