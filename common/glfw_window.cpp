// support: safe to skip on a first read. The window system's side of a window (glfw_window.hpp).
#include "glfw_window.hpp"

#include "error.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <dlfcn.h>
#include <poll.h>

namespace vkt {

namespace {
// Losing the X server (it exited, or was killed) is an I/O error of Xlib, whose default handler
// prints "X connection to :N broken" and calls exit(1): no teardown, no outputs. Xlib's handler
// must not return to the code that met the error, but from libX11 1.7 on, an exit handler set on
// the display is called instead of exit(), and when it returns the display stays broken, every
// later request failing (each with a line of Xlib's on stderr). So the loss is noted, the window
// reports itself closed, and nothing calls into the display again: the frame loop ends as it does
// when a window is closed, the frames rendered finish, teardown runs, the outputs are written.
// The socket is also looked at before each call into GLFW, since the driver's own connection may
// meet the loss first. With an older libX11 the process still exits, after one line that says
// why. The functions are looked up at run time (GLFW has loaded libX11 for its X11 platform), so
// neither a build without X11 nor an older libX11 needs them.
struct XDisplay;
using XIoErrorHandler = int (*)(XDisplay*);
using XIoExitHandler = void (*)(XDisplay*, void*);
std::atomic<bool> xDisplayLost{false};
bool displaySurvives = false; // an exit handler is set: the run goes on after the loss
XDisplay* x11Display = nullptr;
int (*x11ConnectionNumber)(XDisplay*) = nullptr;

void noteDisplayLost() {
    if (!xDisplayLost.exchange(true))
        std::fputs(displaySurvives ? "warning: the X display was lost: the run ends as if its window had been closed\n"
                                   : "error: the X display was lost; this libX11 (before 1.7) ends the run at once\n",
                   stderr);
}
int onDisplayIoError(XDisplay*) {
    noteDisplayLost();
    return 0;
}
void onDisplayIoExit(XDisplay*, void*) {} // returning keeps the process alive

void handleDisplayLoss() {
    auto display = reinterpret_cast<XDisplay* (*)()>(dlsym(RTLD_DEFAULT, "glfwGetX11Display"));
    auto setHandler = reinterpret_cast<XIoErrorHandler (*)(XIoErrorHandler)>(dlsym(RTLD_DEFAULT, "XSetIOErrorHandler"));
    auto setExit =
        reinterpret_cast<void (*)(XDisplay*, XIoExitHandler, void*)>(dlsym(RTLD_DEFAULT, "XSetIOErrorExitHandler"));
    x11Display = display ? display() : nullptr; // null on another platform
    if (!x11Display || !setHandler) return;
    if (setExit) {
        setExit(x11Display, onDisplayIoExit, nullptr);
        displaySurvives = true;
        x11ConnectionNumber = reinterpret_cast<int (*)(XDisplay*)>(dlsym(RTLD_DEFAULT, "XConnectionNumber"));
    }
    setHandler(onDisplayIoError);
}

// True once the display is lost: noted by Xlib's handler, or seen on the socket (the server hung
// up), which costs a poll() and no round trip.
bool displayGone() {
    if (xDisplayLost) return true;
    if (!x11ConnectionNumber) return false;
    pollfd socket{.fd = x11ConnectionNumber(x11Display), .events = 0, .revents = 0};
    if (poll(&socket, 1, 0) == 1 && (socket.revents & (POLLHUP | POLLERR))) noteDisplayLost();
    return xDisplayLost;
}

bool ensureGlfw() {
    static const bool ok = [] {
        glfwSetErrorCallback([](int, const char*) {}); // failures are reported through return values
        if (glfwInit() != GLFW_TRUE) return false;
        std::atexit([] {
            if (!displayGone()) glfwTerminate(); // a lost display has nothing left to close
        });
        handleDisplayLoss();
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

GlfwWindow::GlfwWindow(const std::string& title, Extent2D size) {
    if (!ensureGlfw()) throw Error("glfwInit failed: no window system");
    //> no-api
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API); // Vulkan draws; no OpenGL context
    //< no-api
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_.reset(
        glfwCreateWindow(static_cast<int>(size.width), static_cast<int>(size.height), title.c_str(), nullptr, nullptr));
    GLFWwindow* const w = window_.get();
    if (!w)
        throw Error("glfwCreateWindow failed for a " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                    " window");
    glfwSetWindowUserPointer(w, this);
    glfwGetFramebufferSize(w, &width_, &height_);
    iconified_ = glfwGetWindowAttrib(w, GLFW_ICONIFIED) == GLFW_TRUE;
    // GLFW calls these from pollEvents/waitEvents when the state changes.
    glfwSetFramebufferSizeCallback(w, [](GLFWwindow* window, int width, int height) {
        auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
        self->resized_ = true;
        self->width_ = width;
        self->height_ = height;
    });
    glfwSetWindowIconifyCallback(w, [](GLFWwindow* window, int iconified) {
        static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window))->iconified_ = iconified == GLFW_TRUE;
    });
    // Escape closes the window, like the close button; R resets the view; every other press is kept
    // for takePressed.
    glfwSetKeyCallback(w, [](GLFWwindow* window, int key, int, int action, int) {
        if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(window, GLFW_TRUE);
        auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
        if (key == GLFW_KEY_R && action == GLFW_PRESS) self->input_.reset = true;
        if (action == GLFW_PRESS) self->pressed_.insert(key);
    });
    // A drag is the cursor's motion while a button is held: a turn with the left button, a pan
    // with the right one or with Shift. A non-finite position (which no window system sends) is
    // ignored, so that nothing downstream sees a NaN.
    glfwGetCursorPos(w, &cursorX_, &cursorY_);
    glfwSetCursorPosCallback(w, [](GLFWwindow* window, double x, double y) {
        auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        const double dx = x - self->cursorX_, dy = y - self->cursorY_;
        self->cursorX_ = x;
        self->cursorY_ = y;
        const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                           glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        if (right || (left && shift)) {
            self->input_.panX += dx;
            self->input_.panY += dy;
        } else if (left) {
            self->input_.turnX += dx;
            self->input_.turnY += dy;
        }
    });
    glfwSetScrollCallback(w, [](GLFWwindow* window, double, double y) {
        if (std::isfinite(y)) static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window))->input_.scroll += y;
    });
}

ViewInput GlfwWindow::takeViewInput() {
    const ViewInput taken = input_;
    input_ = {};
    return taken;
}

bool GlfwWindow::takePressed(int key) {
    return pressed_.erase(key) != 0;
}

void GlfwWindowDeleter::operator()(GLFWwindow* window) const {
    if (!displayGone()) glfwDestroyWindow(window); // with the display lost, each X request would fail
}

Extent2D GlfwWindow::framebufferSize() const {
    int w = 0, h = 0;
    if (displayGone()) return {static_cast<uint32_t>(width_), static_cast<uint32_t>(height_)};
    glfwGetFramebufferSize(window_.get(), &w, &h);
    return {static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
}

bool GlfwWindow::shouldClose() const {
    return displayGone() || glfwWindowShouldClose(window_.get()) == GLFW_TRUE;
}

bool GlfwWindow::takeResized() {
    const bool was = resized_;
    resized_ = false;
    return was;
}

void GlfwWindow::pollEvents() const {
    if (!displayGone()) glfwPollEvents();
}
void GlfwWindow::waitEvents() const {
    if (!displayGone()) glfwWaitEventsTimeout(0.05);
}

} // namespace vkt
