#include "render_app.hpp"

#include "error.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace vkt {

RenderSetup createRenderSetup(const ChapterInfo& chapter, const Options& options, DeviceRequirements requirements,
                              VkPresentModeKHR presentMode) {
    RenderSetup s;
    const bool headless = useHeadless(options);
    InstanceConfig config{.appName = chapter.name, .validation = options.validation};
    if (!headless) config.extensions = windowInstanceExtensions();
    s.instance = createInstance(config);

    const Extent2D size = options.size.value_or(Extent2D{800, 600});
    if (!headless) {
        s.window = std::make_unique<Window>(chapter.name, size, s.instance.handle);
        requirements.needPresent = true;
        requirements.extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    s.device = selectAndCreateDevice(s.instance.handle, s.window ? s.window->surface : VK_NULL_HANDLE, requirements,
                                     options.device);
    if (s.window) {
        std::string note;
        presentMode = choosePresentMode(querySurfaceSupport(s.device.physical, s.window->surface).presentModes, presentMode, &note);
        if (!note.empty()) std::printf("%s\n", note.c_str());
    }
    s.loop = std::make_unique<FrameLoop>(
        FrameLoopConfig{.device = &s.device, .window = s.window.get(), .size = size, .presentMode = presentMode});
    std::printf("%s on %s, %ux%u, %s\n", chapter.name.c_str(), s.device.info.name.c_str(), s.loop->extent().width,
                s.loop->extent().height, headless ? "headless" : presentModeName(presentMode));
    return s;
}

VkClearColorValue animatedClearColour(double seconds) {
    const double third = 2.0943951023931953; // 2*pi/3
    return {{static_cast<float>(0.5 + 0.5 * std::sin(seconds)), static_cast<float>(0.5 + 0.5 * std::sin(seconds + third)),
             static_cast<float>(0.5 + 0.5 * std::sin(seconds + 2 * third)), 1.0f}};
}

//> run-frames
uint64_t runFrames(RenderSetup& s, const Options& options, const RecordFrame& record) {
    FrameLoop& loop = *s.loop;
    // Headless renders one frame unless told otherwise; a window runs until it is closed.
    const uint64_t frames = options.frames.value_or(loop.headless() ? 1 : 0);
    const bool wantImage = !options.output.empty() || !options.outputFloat.empty();
    const auto start = std::chrono::steady_clock::now();
    uint64_t rendered = 0;
    while (frames == 0 || rendered < frames) {
        const std::optional<Frame> frame = loop.begin();
        if (!frame) break; // the window was closed
        const double seconds = options.dt ? static_cast<double>(frame->number) * *options.dt
                                          : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const ImageState last = record(*frame, seconds);
        // A window can be closed at any frame, so windowed every frame may be the last: read each
        // back. Headless, only the last one is.
        const bool readback = wantImage && (!loop.headless() || rendered + 1 == frames);
        loop.end(*frame, last, readback);
        ++rendered;
    }
    loop.waitIdle();
    if (rendered > 0 && wantImage) {
        const Image8 image = loop.lastImage();
        if (!options.output.empty()) {
            writePng(options.output, image);
            std::printf("wrote %s\n", options.output.c_str());
        }
        if (!options.outputFloat.empty()) {
            // Chapters 03-06 render into an 8-bit sRGB target: this is that image, decoded to linear.
            writePfm(options.outputFloat, image.width, image.height, decodeToLinear(image));
            std::printf("wrote %s\n", options.outputFloat.c_str());
        }
    }
    if (!options.timings.empty()) {
        loop.writeTimings(options.timings);
        std::printf("wrote %s\n", options.timings.c_str());
    }
    std::printf("frames rendered: %llu\n", static_cast<unsigned long long>(rendered));
    if (!loop.headless()) std::printf("swapchain recreations: %u\n", loop.recreations());
    return rendered;
}
//< run-frames

} // namespace vkt
