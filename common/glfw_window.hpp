// Support: a GLFW window without a client API, its events and its state. Chapter 03 makes the
// window's Vulkan surface (window.hpp there); everything here is the window system's side.
//
// support: safe to skip on a first read.
#pragma once

#include "options.hpp"

#include <memory>
#include <set>
#include <string>
#include <vector>

struct GLFWwindow;

namespace vkt {

// True when a window system is reachable (DISPLAY or WAYLAND_DISPLAY set and GLFW initialises).
bool displayAvailable();

// Decides the mode of a rendering chapter: --headless, or no display, means headless.
bool useHeadless(const Options& options);

// The instance extensions the window system needs (VK_KHR_surface plus the platform's).
std::vector<std::string> windowInstanceExtensions();

// Destroys a GLFW window (glfw_window.cpp, where GLFW's header is included).
struct GlfwWindowDeleter {
    void operator()(GLFWwindow* window) const;
};

// What the pointer and the keyboard asked of the view since it was last taken: drags in pixels of
// the window (x to the right, y down), the wheel in notches (positive away from the user), and
// whether R (reset the view) was pressed.
struct ViewInput {
    double turnX = 0, turnY = 0; // dragged with the left button
    double panX = 0, panY = 0;   // dragged with the right button, or with Shift and the left
    double scroll = 0;
    bool reset = false;
    bool any() const { return turnX != 0 || turnY != 0 || panX != 0 || panY != 0 || scroll != 0 || reset; }
};

// A resizable window with no OpenGL context; Escape closes it. Neither copied nor moved: the
// GLFW callbacks hold its address.
class GlfwWindow {
  public:
    GlfwWindow(const std::string& title, Extent2D size);
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    GLFWwindow* handle() const { return window_.get(); }
    Extent2D framebufferSize() const; // asks the window system; 0x0 while minimized on some platforms
    // Iconified, or a zero-sized framebuffer: the state the callbacks last reported, so asking
    // costs no round trip to the window system (the frame loop asks every frame).
    bool minimized() const { return iconified_ || width_ == 0 || height_ == 0; }
    bool shouldClose() const; // closed, or its display lost (the X server went away)
    bool takeResized();       // true once after the framebuffer size callback fired
    void pollEvents() const;
    void waitEvents() const;   // blocks briefly; used while minimized
    ViewInput takeViewInput(); // what the callbacks gathered since the last call, then nothing
    // Whether `key` (a GLFW_KEY_*) was pressed since the last call for it: a toggle's key.
    bool takePressed(int key);

  private:
    std::unique_ptr<GLFWwindow, GlfwWindowDeleter> window_;
    bool resized_ = false;
    bool iconified_ = false;
    int width_ = 0, height_ = 0; // the framebuffer size, kept current by its callback
    ViewInput input_;
    std::set<int> pressed_;            // keys pressed and not yet taken
    double cursorX_ = 0, cursorY_ = 0; // where the last cursor event was
};

} // namespace vkt
