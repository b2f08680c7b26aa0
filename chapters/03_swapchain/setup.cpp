#include "setup.hpp"

#include "outputs.hpp"
#include "vk_text.hpp"

#include <cmath>
#include <cstdio>

namespace vkt {

namespace {

Extent2D requestedSize(const Options& options) {
    return options.size.value_or(Extent2D{800, 600});
}

} // namespace

Instance createAppInstance(const ChapterInfo& chapter, const Options& options, bool headless) {
    InstanceConfig config{.appName = chapter.name, .validation = options.validation};
    if (!headless) config.extensions = windowInstanceExtensions();
    return createInstance(config);
}

std::unique_ptr<Window> createAppWindow(const ChapterInfo& chapter, const Options& options, const Instance& instance,
                                        bool headless) {
    if (headless) return nullptr;
    return std::make_unique<Window>(chapter.name, requestedSize(options), instance.handle);
}

Device createAppDevice(const Instance& instance, const Window* window, DeviceRequirements requirements,
                       const Options& options) {
    if (window) {
        requirements.needPresent = true;
        requirements.extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    return selectAndCreateDevice(instance.handle, window ? window->surface.handle : VK_NULL_HANDLE, requirements,
                                 options.device);
}

FrameLoopConfig appLoopConfig(const Options& options, const Device& device, Window* window, VkImageUsageFlags usage) {
    VkPresentModeKHR presentMode = parsePresentMode(options.presentMode);
    if (window) {
        std::string note;
        presentMode =
            choosePresentMode(querySurfaceSupport(device.physical, window->surface).presentModes, presentMode, &note);
        if (!note.empty()) std::printf("%s\n", note.c_str());
    }
    return {.device = &device,
            .window = window,
            .size = requestedSize(options),
            .presentMode = presentMode,
            .harness = harnessConfig(options, window != nullptr),
            .extraUsage = usage};
}

void announceRun(const ChapterInfo& chapter, const Options& options, const Device& device, const FrameLoop& loop) {
    checkOutputsAgainstInputs(chapter, options); // what the files read so far named, before any frame
    std::printf("%s on %s, %ux%u, %s\n", chapter.name.c_str(), device.info.name.c_str(), loop.extent().width,
                loop.extent().height, loop.headless() ? "headless" : presentModeName(loop.presentMode()));
}

VkClearColorValue animatedClearColour(double seconds) {
    const double third = 2.0943951023931953; // 2*pi/3
    return {{static_cast<float>(0.5 + 0.5 * std::sin(seconds)),
             static_cast<float>(0.5 + 0.5 * std::sin(seconds + third)),
             static_cast<float>(0.5 + 0.5 * std::sin(seconds + 2 * third)), 1.0f}};
}

} // namespace vkt
