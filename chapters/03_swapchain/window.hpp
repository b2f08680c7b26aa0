// Chapter 03: a GLFW window without a client API, and its VkSurfaceKHR.
#pragma once

#include "options.hpp"
#include "owner.hpp"

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace vkt {

// True when a window system is reachable (DISPLAY or WAYLAND_DISPLAY set and GLFW initialises).
bool displayAvailable();

// The instance extensions the window system needs (VK_KHR_surface plus the platform's).
std::vector<std::string> windowInstanceExtensions();

// Decides the mode of a rendering chapter: --headless, or no display, means headless.
bool useHeadless(const Options& options);

// Destroys a GLFW window (window.cpp, where GLFW's header is included).
struct GlfwWindowDeleter {
    void operator()(GLFWwindow* window) const;
};

// Owns the GLFW window and its surface, destroyed surface first; neither copied nor moved (the
// GLFW callbacks hold its address). The surface must go before the instance.
class Window {
  public:
    Window(const std::string& title, Extent2D size, VkInstance instance);
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

  private:
    std::unique_ptr<GLFWwindow, GlfwWindowDeleter> glfw_;

  public:
    Owner<VkInstance, VkSurfaceKHR, vkDestroySurfaceKHR> surface;

    Extent2D framebufferSize() const; // asks the window system; 0x0 while minimized on some platforms
    // Iconified, or a zero-sized framebuffer: the state the callbacks last reported, so asking
    // costs no round trip to the window system (the frame loop asks every frame).
    bool minimized() const { return iconified_ || width_ == 0 || height_ == 0; }
    bool shouldClose() const;
    bool takeResized(); // true once after the framebuffer size callback fired
    void pollEvents() const;
    void waitEvents() const; // blocks briefly; used while minimized

  private:
    bool resized_ = false;
    bool iconified_ = false;
    int width_ = 0, height_ = 0; // the framebuffer size, kept current by its callback
};

} // namespace vkt
