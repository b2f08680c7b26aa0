// Chapter 01: the instance.
//
// Adds: the Vulkan loader's version, the instance layers and extensions on this machine, an
// instance created with the Khronos validation layer (synchronization validation included) and a
// debug messenger that prints and counts what the layer reports.
// This folder's calls: vkt::loaderVersion, vkt::availableLayers, vkt::availableInstanceExtensions,
// vkt::createInstance (instance.hpp); VK_CHECK (check.hpp); common/'s: vkt::runChapter (app.hpp).
#include "app.hpp"
#include "check.hpp"
#include "instance.hpp"
#include "vk_text.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

const vkt::ChapterInfo kChapter{
    .name = "01_instance",
    .summary =
        "Lists the Vulkan loader version, instance layers and extensions, and creates an instance with validation.",
    .groups = 0,
    .extraFlags = {{"--demo-validation-error", "", "make one deliberate invalid call, to see validation report it"},
                   {"--demo-leak", "",
                    "leave one object undestroyed, to see validation report it at vkDestroyInstance"}},
};

bool enabled(const std::vector<std::string>& list, const char* name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}

//> demo-validation-error
// A messenger whose severity mask is empty breaks a valid-usage rule
// (VUID-VkDebugUtilsMessengerCreateInfoEXT-messageSeverity-requiredbitmask). The layer reports
// it through our messenger; under --validation strict the program then exits with code 3.
void makeDeliberateInvalidCall(const vkt::Instance& instance) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance.handle, "vkCreateDebugUtilsMessengerEXT"));
    VkDebugUtilsMessengerCreateInfoEXT info = vkt::messengerCreateInfo();
    info.messageSeverity = 0; // the invalid part
    // If the driver creates it anyway, its owner destroys it at the end of this function.
    vkt::Owner<VkInstance, VkDebugUtilsMessengerEXT, vkt::destroyDebugMessenger> messenger(instance.handle);
    (void)create(instance.handle, &info, nullptr, &messenger.handle);
}
//< demo-validation-error

//> demo-leak
// A second messenger that is never destroyed; it listens to verbose messages only, so it does not
// hear the error itself. The layer reports the leak while vkDestroyInstance runs, after our own
// messenger is gone: only the messenger chained into vkCreateInstance hears it, and hands it to
// the harness's message counting, which outlives every instance, so strict mode counts it.
void leakOneObject(const vkt::Instance& instance) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance.handle, "vkCreateDebugUtilsMessengerEXT"));
    VkDebugUtilsMessengerCreateInfoEXT info = vkt::messengerCreateInfo();
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_VERBOSE_BIT_EXT;
    VkDebugUtilsMessengerEXT leaked = VK_NULL_HANDLE;
    VK_CHECK(create(instance.handle, &info, nullptr, &leaked));
}
//< demo-leak

void run(const vkt::Options& options) {
    std::printf("Vulkan loader: %s\n", vkt::versionString(vkt::loaderVersion()).c_str());

    //> create
    vkt::Instance instance = vkt::createInstance({.appName = kChapter.name, .validation = options.validation});
    //< create
    std::printf("instance created for Vulkan %s\n", vkt::versionString(instance.apiVersion).c_str());

    const auto layers = vkt::availableLayers();
    std::printf("\ninstance layers (%zu), * = enabled:\n", layers.size());
    for (const VkLayerProperties& layer : layers)
        std::printf("  %c %-40s spec %-9s %s\n", enabled(instance.enabledLayers, layer.layerName) ? '*' : ' ',
                    layer.layerName, vkt::versionString(layer.specVersion).c_str(), layer.description);

    const auto extensions = vkt::availableInstanceExtensions();
    std::printf("\ninstance extensions (%zu), * = enabled:\n", extensions.size());
    for (const VkExtensionProperties& ext : extensions)
        std::printf("  %c %-44s rev %u\n", enabled(instance.enabledExtensions, ext.extensionName) ? '*' : ' ',
                    ext.extensionName, ext.specVersion);
    if (instance.validationEnabled)
        for (const VkExtensionProperties& ext : vkt::availableInstanceExtensions(vkt::kValidationLayer))
            if (enabled(instance.enabledExtensions, ext.extensionName) &&
                std::none_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
                    return std::strcmp(e.extensionName, ext.extensionName) == 0;
                }))
                std::printf("  * %-44s rev %u (from %s)\n", ext.extensionName, ext.specVersion, vkt::kValidationLayer);

    std::printf("\nvalidation: %s\n", instance.validationEnabled ? "on, with synchronization validation" : "off");
    if (options.has("--demo-validation-error")) {
        if (!instance.validationEnabled)
            throw vkt::Error("--demo-validation-error needs validation (drop --validation off)");
        std::printf("making one deliberate invalid call...\n");
        makeDeliberateInvalidCall(instance);
    }
    if (options.has("--demo-leak")) {
        if (!instance.validationEnabled) throw vkt::Error("--demo-leak needs validation (drop --validation off)");
        std::printf("leaving one debug messenger undestroyed...\n");
        leakOneObject(instance);
    }
    // instance's destructor destroys the messenger, then the instance.
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
