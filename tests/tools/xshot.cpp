// xshot WINDOW-ID OUT.png: the window's pixels as the X server has them, written as PNG.
// xshot --close WINDOW-ID:  asks the window to close (WM_DELETE_WINDOW), as a close button does.
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stb_image_write.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc == 3 && std::string(argv[1]) == "--close") {
        Display* d = XOpenDisplay(nullptr);
        if (!d) return 1;
        XEvent e{};
        e.xclient.type = ClientMessage;
        e.xclient.window = std::strtoul(argv[2], nullptr, 0);
        e.xclient.message_type = XInternAtom(d, "WM_PROTOCOLS", False);
        e.xclient.format = 32;
        e.xclient.data.l[0] = static_cast<long>(XInternAtom(d, "WM_DELETE_WINDOW", False));
        e.xclient.data.l[1] = CurrentTime;
        const Status ok = XSendEvent(d, e.xclient.window, False, NoEventMask, &e);
        XCloseDisplay(d);
        return ok ? 0 : 1;
    }
    if (argc != 3) {
        std::fprintf(stderr, "usage: xshot WINDOW-ID OUT.png\n");
        return 2;
    }
    Display* display = XOpenDisplay(nullptr);
    if (!display) {
        std::fprintf(stderr, "xshot: cannot open display\n");
        return 1;
    }
    const Window window = std::strtoul(argv[1], nullptr, 0);
    XWindowAttributes attrs{};
    if (!XGetWindowAttributes(display, window, &attrs)) {
        std::fprintf(stderr, "xshot: no window %s\n", argv[1]);
        return 1;
    }
    XImage* image = XGetImage(display, window, 0, 0, attrs.width, attrs.height, AllPlanes, ZPixmap);
    if (!image) {
        std::fprintf(stderr, "xshot: XGetImage failed\n");
        return 1;
    }
    std::vector<unsigned char> rgba(size_t(attrs.width) * attrs.height * 4);
    for (int y = 0; y < attrs.height; ++y)
        for (int x = 0; x < attrs.width; ++x) {
            const unsigned long p = XGetPixel(image, x, y);
            unsigned char* o = &rgba[(size_t(y) * attrs.width + x) * 4];
            o[0] = (p & image->red_mask) >> 16;
            o[1] = (p & image->green_mask) >> 8;
            o[2] = p & image->blue_mask;
            o[3] = 255;
        }
    XDestroyImage(image);
    XCloseDisplay(display);
    if (!stbi_write_png(argv[2], attrs.width, attrs.height, 4, rgba.data(), attrs.width * 4)) {
        std::fprintf(stderr, "xshot: cannot write %s\n", argv[2]);
        return 1;
    }
    std::printf("%dx%d\n", attrs.width, attrs.height);
    return 0;
}
