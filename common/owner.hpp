// One owner type for the Vulkan objects a device creates: move-only, the raw handle public, the
// object destroyed with its vkDestroy* function when the owner goes. Each chapter names the
// owners of the objects it teaches (chapter 04: `using RenderPass = DeviceObject<VkRenderPass,
// vkDestroyRenderPass>;`), and every later chapter uses them.
//
// Owners are declared in creation order, so they are destroyed in the reverse order. The frame
// loop waits for the GPU when it ends, before anything declared after it goes. An owner destroyed
// while an exception unwinds cannot know whether a frame in flight still uses its object, so it
// waits for the device first.
#pragma once

#include <vulkan/vulkan.h>

#include <exception>
#include <utility>

namespace vkt {

// Waits for the device when called during stack unwinding (see above); otherwise does nothing.
inline void waitIfUnwinding(VkDevice device) {
    if (device != VK_NULL_HANDLE && std::uncaught_exceptions() > 0) vkDeviceWaitIdle(device);
}

template <typename Handle, auto Destroy> class DeviceObject {
  public:
    DeviceObject() = default;
    // Empty, for a creation call to fill: vkCreateX(device, &info, nullptr, &owner.handle).
    explicit DeviceObject(VkDevice dev) noexcept : device(dev) {}
    DeviceObject(VkDevice dev, Handle h) noexcept : device(dev), handle(h) {}
    DeviceObject(const DeviceObject&) = delete;
    DeviceObject& operator=(const DeviceObject&) = delete;
    DeviceObject(DeviceObject&& o) noexcept : device(o.device), handle(std::exchange(o.handle, VK_NULL_HANDLE)) {}
    DeviceObject& operator=(DeviceObject&& o) noexcept {
        if (this != &o) {
            reset();
            device = o.device;
            handle = std::exchange(o.handle, VK_NULL_HANDLE);
        }
        return *this;
    }
    ~DeviceObject() { reset(); }

    void reset() noexcept {
        if (handle == VK_NULL_HANDLE) return;
        waitIfUnwinding(device);
        Destroy(device, handle, nullptr);
        handle = VK_NULL_HANDLE;
    }
    operator Handle() const { return handle; } // pass the owner where Vulkan wants the handle

    VkDevice device = VK_NULL_HANDLE;
    Handle handle = VK_NULL_HANDLE;
};

} // namespace vkt
