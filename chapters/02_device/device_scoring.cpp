#include "device_scoring.hpp"

#include "error.hpp"

#include <algorithm>
#include <bit>

namespace vkt {

const char* featureName(Feature feature) {
    constexpr const char* kNames[kFeatureCount] = {
        "samplerAnisotropy", "sampleRateShading",       "shaderFloat16",
        "synchronization2",  "pipelineStatisticsQuery", "dynamicRendering",
    };
    return kNames[static_cast<size_t>(feature)];
}

std::optional<QueueChoice> chooseQueues(const PhysicalDeviceInfo& device, bool needPresent) {
    const auto& families = device.queueFamilies;
    auto has = [&](uint32_t i, VkQueueFlags f) { return (families[i].flags & f) == f && families[i].queueCount > 0; };

    // Graphics: the first family that does graphics *and* presents when a window needs it, so one
    // queue does both; else the first graphics family with compute; else any graphics family.
    std::optional<uint32_t> graphics;
    int bestRank = -1;
    for (uint32_t i = 0; i < families.size(); ++i) {
        if (!has(i, VK_QUEUE_GRAPHICS_BIT)) continue;
        const int rank = (needPresent && families[i].canPresent ? 2 : 0) + (has(i, VK_QUEUE_COMPUTE_BIT) ? 1 : 0);
        if (rank > bestRank) {
            bestRank = rank;
            graphics = i;
        }
    }
    if (!graphics) return std::nullopt;

    QueueChoice choice{.graphics = *graphics};
    if (families[*graphics].canPresent)
        choice.present = *graphics;
    else
        for (uint32_t i = 0; i < families.size() && !choice.present; ++i)
            if (families[i].canPresent && families[i].queueCount > 0) choice.present = i;
    if (needPresent && !choice.present) return std::nullopt;

    //> most-dedicated
    // Dedicated families: the one with the fewest other capabilities is the most "dedicated".
    auto mostDedicated = [&](VkQueueFlags want, VkQueueFlags exclude) -> std::optional<uint32_t> {
        std::optional<uint32_t> best;
        int bestExtra = 1 << 30;
        for (uint32_t i = 0; i < families.size(); ++i) {
            if (!has(i, want) || (families[i].flags & exclude) != 0) continue;
            const int extra = std::popcount(families[i].flags & ~want);
            if (extra < bestExtra) {
                bestExtra = extra;
                best = i;
            }
        }
        return best;
    };
    choice.compute = mostDedicated(VK_QUEUE_COMPUTE_BIT, VK_QUEUE_GRAPHICS_BIT);
    choice.transfer = mostDedicated(VK_QUEUE_TRANSFER_BIT, VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT);
    //< most-dedicated
    return choice;
}

DeviceScore scoreDevice(const PhysicalDeviceInfo& device, const DeviceRequirements& req) {
    DeviceScore s;
    auto versionText = [](uint32_t v) {
        return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v));
    };
    if (device.apiVersion < req.minApiVersion)
        s.rejections.push_back("supports Vulkan " + versionText(device.apiVersion) + ", needs " +
                               versionText(req.minApiVersion));
    for (const std::string& ext : req.extensions)
        if (std::find(device.extensions.begin(), device.extensions.end(), ext) == device.extensions.end())
            s.rejections.push_back("lacks the device extension " + ext);
    for (Feature f : req.requiredFeatures)
        if (!device.features[static_cast<size_t>(f)])
            s.rejections.push_back(std::string("lacks the feature ") + featureName(f));
    const auto queues = chooseQueues(device, req.needPresent);
    if (!queues) {
        const bool anyGraphics =
            std::any_of(device.queueFamilies.begin(), device.queueFamilies.end(),
                        [](const QueueFamilyInfo& q) { return (q.flags & VK_QUEUE_GRAPHICS_BIT) != 0; });
        s.rejections.push_back(anyGraphics ? "no queue family can present to the window surface"
                                           : "has no graphics queue family");
    }
    s.suitable = s.rejections.empty();
    if (!s.suitable) return s;

    //> score-points
    auto add = [&](int points, const std::string& why) {
        s.score += points;
        s.points.push_back("+" + std::to_string(points) + " " + why);
    };
    switch (device.type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: add(1000, "discrete GPU"); break;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: add(500, "integrated GPU"); break;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: add(200, "virtual GPU"); break;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: add(100, "CPU implementation"); break;
    default: break;
    }
    VkDeviceSize localBytes = 0;
    for (const VkMemoryHeap& heap : device.memoryHeaps)
        if (heap.flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) localBytes = std::max(localBytes, heap.size);
    const int gib = static_cast<int>(std::min<VkDeviceSize>(localBytes >> 30, 64));
    if (gib > 0) add(gib, "GiB of device-local memory (up to 64)");
    int optional = 0;
    for (Feature f : req.optionalFeatures) optional += device.features[static_cast<size_t>(f)] ? 1 : 0;
    if (optional > 0) add(10 * optional, "optional features supported (10 each)");
    if (queues->compute) add(20, "dedicated compute queue family");
    if (queues->transfer) add(20, "dedicated transfer queue family");
    //< score-points
    return s;
}

size_t chooseDevice(const std::vector<PhysicalDeviceInfo>& devices, const std::vector<DeviceScore>& scores,
                    std::optional<uint32_t> requested) {
    if (devices.empty()) throw Error("no Vulkan physical device found (vkEnumeratePhysicalDevices returned none)");
    auto reasons = [&](size_t i) {
        std::string text;
        for (const std::string& r : scores[i].rejections) text += (text.empty() ? "" : "; ") + r;
        return text;
    };
    if (requested) {
        if (*requested >= devices.size())
            throw Error("--device " + std::to_string(*requested) + ": there are only " +
                        std::to_string(devices.size()) + " physical device(s), indices 0.." +
                        std::to_string(devices.size() - 1));
        if (!scores[*requested].suitable)
            throw Error("--device " + std::to_string(*requested) + " (" + devices[*requested].name +
                        ") is unsuitable: " + reasons(*requested));
        return *requested;
    }
    std::optional<size_t> best;
    for (size_t i = 0; i < devices.size(); ++i)
        if (scores[i].suitable && (!best || scores[i].score > scores[*best].score)) best = i;
    if (!best) {
        std::string text = "no suitable GPU:";
        for (size_t i = 0; i < devices.size(); ++i)
            text += " [" + std::to_string(i) + "] " + devices[i].name + ": " + reasons(i) + ".";
        throw Error(text);
    }
    return *best;
}

} // namespace vkt
