#include "device.hpp"

#include "check.hpp"
#include "enumerate.hpp"

#include <cstring>
#include <set>

namespace vkt {

//> feature-chain
FeatureChain::FeatureChain(uint32_t deviceApiVersion) {
    // Chain only the structs the device's version defines: a 1.1 device must not see Vulkan12Features.
    void** tail = &core_.pNext;
    if (deviceApiVersion >= VK_API_VERSION_1_2) {
        *tail = &v11_;
        v11_.pNext = &v12_;
        tail = &v12_.pNext;
    }
    if (deviceApiVersion >= VK_API_VERSION_1_3) *tail = &v13_;
}
//< feature-chain

VkBool32* FeatureChain::field(Feature feature) {
    const bool has12 = core_.pNext != nullptr, has13 = v12_.pNext != nullptr;
    switch (feature) {
    case Feature::SamplerAnisotropy: return &core_.features.samplerAnisotropy;
    case Feature::SampleRateShading: return &core_.features.sampleRateShading;
    case Feature::ShaderFloat16: return has12 ? &v12_.shaderFloat16 : nullptr;
    case Feature::Synchronization2: return has13 ? &v13_.synchronization2 : nullptr;
    case Feature::PipelineStatisticsQuery: return &core_.features.pipelineStatisticsQuery;
    case Feature::DynamicRendering: return has13 ? &v13_.dynamicRendering : nullptr;
    case Feature::Count: break;
    }
    return nullptr;
}

std::vector<VkPhysicalDevice> enumeratePhysicalDevices(VkInstance instance) {
    return enumerate<VkPhysicalDevice>("vkEnumeratePhysicalDevices", [&](uint32_t* n, VkPhysicalDevice* d) {
        return vkEnumeratePhysicalDevices(instance, n, d);
    });
}

PhysicalDeviceInfo describePhysicalDevice(VkPhysicalDevice device, uint32_t index, VkSurfaceKHR surface) {
    PhysicalDeviceInfo info;
    info.index = index;

    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(device, &props);
    info.name = props.deviceName;
    info.type = props.deviceType;
    info.apiVersion = props.apiVersion;
    info.driverVersion = props.driverVersion;
    info.vendorID = props.vendorID;
    info.deviceID = props.deviceID;
    if (props.apiVersion >= VK_API_VERSION_1_2) {
        VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 props2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &driver};
        vkGetPhysicalDeviceProperties2(device, &props2);
        info.driverName = driver.driverName;
        info.driverInfo = driver.driverInfo;
    }
    info.limits = props.limits;

    FeatureChain chain(props.apiVersion);
    vkGetPhysicalDeviceFeatures2(device, chain.head());
    for (size_t f = 0; f < kFeatureCount; ++f) {
        const VkBool32* value = chain.field(static_cast<Feature>(f));
        info.features[f] = value && *value == VK_TRUE; // a struct the device's version lacks: not supported
    }

    const auto families = enumerate<VkQueueFamilyProperties>(
        "vkGetPhysicalDeviceQueueFamilyProperties",
        [&](uint32_t* n, VkQueueFamilyProperties* f) { vkGetPhysicalDeviceQueueFamilyProperties(device, n, f); });
    for (uint32_t i = 0; i < families.size(); ++i) {
        VkBool32 present = VK_FALSE;
        if (surface != VK_NULL_HANDLE) VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &present));
        info.queueFamilies.push_back(
            {families[i].queueFlags, families[i].queueCount, families[i].timestampValidBits, present == VK_TRUE});
    }

    VkPhysicalDeviceMemoryProperties memory{};
    vkGetPhysicalDeviceMemoryProperties(device, &memory);
    info.memoryHeaps.assign(memory.memoryHeaps, memory.memoryHeaps + memory.memoryHeapCount);
    info.memoryTypes.assign(memory.memoryTypes, memory.memoryTypes + memory.memoryTypeCount);

    for (const VkExtensionProperties& e : enumerate<VkExtensionProperties>(
             "vkEnumerateDeviceExtensionProperties", [&](uint32_t*n, VkExtensionProperties*p) {
                 return vkEnumerateDeviceExtensionProperties(device, nullptr, n, p);
             }))
        info.extensions.emplace_back(e.extensionName);
    return info;
}

Device createDevice(VkPhysicalDevice physical, const PhysicalDeviceInfo& info, const DeviceRequirements& requirements,
                    const QueueChoice& queues) {
    Device d;
    d.physical = physical;
    d.info = info;
    d.families = queues;

    //> queue-infos
    // One queue from each distinct family; Vulkan forbids naming a family twice.
    std::set<uint32_t> unique{queues.graphics};
    for (const auto& f : {queues.present, queues.compute, queues.transfer})
        if (f) unique.insert(*f);
    const float priority = 1.0f;
    std::vector<VkDeviceQueueCreateInfo> queueInfos;
    for (uint32_t family : unique)
        queueInfos.push_back({.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                              .queueFamilyIndex = family,
                              .queueCount = 1,
                              .pQueuePriorities = &priority});
    //< queue-infos

    // Turn on exactly what is required (scoring guaranteed support) and what is optional and present.
    // A supported feature's struct is in the chain, so field() finds its member.
    FeatureChain enable(info.apiVersion);
    const auto turnOn = [&](Feature f) {
        if (VkBool32* value = enable.field(f)) *value = VK_TRUE;
    };
    for (Feature f : requirements.requiredFeatures) {
        if (!info.features[static_cast<size_t>(f)])
            throw Error(info.name + " lacks the required feature " + featureName(f));
        turnOn(f);
    }
    for (Feature f : requirements.optionalFeatures)
        if (info.features[static_cast<size_t>(f)]) turnOn(f);
    for (size_t f = 0; f < kFeatureCount; ++f) {
        const VkBool32* value = enable.field(static_cast<Feature>(f));
        d.enabled[f] = value && *value == VK_TRUE;
    }

    std::vector<const char*> extensions;
    for (const std::string& e : requirements.extensions) {
        extensions.push_back(e.c_str());
        d.enabledExtensions.push_back(e);
    }
    //> device-create-info
    const VkDeviceCreateInfo createInfo{
        .sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
        .pNext = enable.head(), // VkPhysicalDeviceFeatures2 replaces pEnabledFeatures
        .queueCreateInfoCount = static_cast<uint32_t>(queueInfos.size()),
        .pQueueCreateInfos = queueInfos.data(),
        .enabledExtensionCount = static_cast<uint32_t>(extensions.size()),
        .ppEnabledExtensionNames = extensions.data(),
    };
    VK_CHECK(vkCreateDevice(physical, &createInfo, nullptr, &d.handle));

    vkGetDeviceQueue(d.handle, queues.graphics, 0, &d.graphics);
    if (queues.present) vkGetDeviceQueue(d.handle, *queues.present, 0, &d.present);
    vkGetDeviceQueue(d.handle, d.computeFamily(), 0, &d.compute);
    vkGetDeviceQueue(d.handle, d.transferFamily(), 0, &d.transfer);
    //< device-create-info
    return d;
}

Device selectAndCreateDevice(VkInstance instance, VkSurfaceKHR surface, const DeviceRequirements& requirements,
                             std::optional<uint32_t> requested) {
    const std::vector<VkPhysicalDevice> handles = enumeratePhysicalDevices(instance);
    std::vector<PhysicalDeviceInfo> infos;
    std::vector<DeviceScore> scores;
    for (uint32_t i = 0; i < handles.size(); ++i) {
        infos.push_back(describePhysicalDevice(handles[i], i, surface));
        scores.push_back(scoreDevice(infos.back(), requirements));
    }
    const size_t chosen = chooseDevice(infos, scores, requested);
    return createDevice(handles[chosen], infos[chosen], requirements,
                        *chooseQueues(infos[chosen], requirements.needPresent));
}

} // namespace vkt
