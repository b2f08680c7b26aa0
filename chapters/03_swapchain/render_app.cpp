// support: safe to skip on a first read. RenderApp: setup.hpp's steps, in chapter 03's order.
#include "render_app.hpp"

namespace vkt {

RenderApp::RenderApp(const ChapterInfo& chapter, const Options& opts, DeviceRequirements requirements,
                     VkImageUsageFlags targetUsage)
    : options(opts), headless(useHeadless(options)), instance(createAppInstance(chapter, options, headless)),
      window(createAppWindow(chapter, options, instance, headless)),
      device(createAppDevice(instance, window.get(), std::move(requirements), options)),
      loop(appLoopConfig(options, device, window.get(), targetUsage)) {
    announceRun(chapter, options, device, loop);
}

} // namespace vkt
