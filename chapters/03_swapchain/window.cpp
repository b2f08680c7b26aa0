#include "window.hpp"

#include "check.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>

namespace vkt {

namespace {
bool ensureGlfw() {
    static const bool ok = [] {
        glfwSetErrorCallback([](int, const char*) {}); // failures are reported through return values
        if (glfwInit() != GLFW_TRUE) return false;
        std::atexit(glfwTerminate);
        return true;
    }();
    return ok;
}
} // namespace

bool displayAvailable() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!x11 || !*x11) && (!wayland || !*wayland)) return false;
    return ensureGlfw() && glfwVulkanSupported() == GLFW_TRUE;
}

bool useHeadless(const Options& options) {
    if (options.headless) return true;
    if (displayAvailable()) return false;
    std::printf("no display available: rendering headless\n");
    return true;
}

//> surface-extensions
std::vector<std::string> windowInstanceExtensions() {
    if (!ensureGlfw()) throw Error("glfwInit failed: no window system");
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw Error("GLFW found no Vulkan surface support for this window system");
    return std::vector<std::string>(names, names + count);
}
//< surface-extensions

Window::Window(const std::string& title, Extent2D size, VkInstance instance) : surface(instance) {
    if (!ensureGlfw()) throw Error("glfwInit failed: no window system");
    //> no-api
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API); // Vulkan draws; no OpenGL context
    //< no-api
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfw_.reset(
        glfwCreateWindow(static_cast<int>(size.width), static_cast<int>(size.height), title.c_str(), nullptr, nullptr));
    GLFWwindow* const glfw = glfw_.get();
    if (!glfw)
        throw Error("glfwCreateWindow failed for a " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                    " window");
    glfwSetWindowUserPointer(glfw, this);
    glfwGetFramebufferSize(glfw, &width_, &height_);
    iconified_ = glfwGetWindowAttrib(glfw, GLFW_ICONIFIED) == GLFW_TRUE;
    // GLFW calls these from pollEvents/waitEvents when the state changes.
    glfwSetFramebufferSizeCallback(glfw, [](GLFWwindow* w, int width, int height) {
        auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
        self->resized_ = true;
        self->width_ = width;
        self->height_ = height;
    });
    glfwSetWindowIconifyCallback(glfw, [](GLFWwindow* w, int iconified) {
        static_cast<Window*>(glfwGetWindowUserPointer(w))->iconified_ = iconified == GLFW_TRUE;
    });
    // Escape closes the window, like the close button.
    glfwSetKeyCallback(glfw, [](GLFWwindow* w, int key, int, int action, int) {
        if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(w, GLFW_TRUE);
    });
    //> create-surface
    const VkResult result = glfwCreateWindowSurface(instance, glfw, nullptr, &surface.handle);
    if (result != VK_SUCCESS) throwVkError(result, "glfwCreateWindowSurface", __FILE__, __LINE__);
    //< create-surface
}

void GlfwWindowDeleter::operator()(GLFWwindow* window) const {
    glfwDestroyWindow(window);
}

Extent2D Window::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(glfw_.get(), &w, &h);
    return {static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(glfw_.get()) == GLFW_TRUE;
}

bool Window::takeResized() {
    const bool was = resized_;
    resized_ = false;
    return was;
}

void Window::pollEvents() const {
    glfwPollEvents();
}
void Window::waitEvents() const {
    glfwWaitEventsTimeout(0.05);
}

} // namespace vkt
