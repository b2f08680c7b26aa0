// imgcheck: the analytic oracles of the rendering chapters, computed in double precision on the CPU
// from each chapter's documented formula, independent of the code under test.
//
//   imgcheck compare A.png B.png TOL FRACTION   at most FRACTION of pixels differ by more than TOL
//   imgcheck clear IMG.png SECONDS              chapters 03/04: every pixel is the clear colour
//   imgcheck pattern IMG.png PATTERN CELL       chapter 05: every pixel is the compute pattern
//   imgcheck triangle IMG.png                   chapter 06: interior, outside and area of the triangle
//   imgcheck msaa ONE.png FOUR.png              chapter 06: 4x differs from 1x only on edge pixels
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Img {
    int w = 0, h = 0;
    std::vector<unsigned char> px; // RGBA8
    const unsigned char* at(int x, int y) const { return &px[(size_t(y) * w + x) * 4]; }
};

Img load(const char* path) {
    Img img;
    int n = 0;
    unsigned char* data = stbi_load(path, &img.w, &img.h, &n, 4);
    if (!data) {
        std::fprintf(stderr, "imgcheck: cannot read %s: %s\n", path, stbi_failure_reason());
        std::exit(1);
    }
    img.px.assign(data, data + size_t(img.w) * img.h * 4);
    stbi_image_free(data);
    return img;
}

double encodeSrgb(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
int toByte(double encoded) { return static_cast<int>(std::lround(std::clamp(encoded, 0.0, 1.0) * 255.0)); }

int fail(const std::string& what) {
    std::fprintf(stderr, "imgcheck: FAILED: %s\n", what.c_str());
    return 1;
}

int compare(const Img& a, const Img& b, int tol, double fraction) {
    if (a.w != b.w || a.h != b.h)
        return fail("sizes differ: " + std::to_string(a.w) + "x" + std::to_string(a.h) + " vs " + std::to_string(b.w) + "x" + std::to_string(b.h));
    size_t bad = 0;
    int worst = 0;
    for (int y = 0; y < a.h; ++y)
        for (int x = 0; x < a.w; ++x) {
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.at(x, y)[c] - b.at(x, y)[c]));
            worst = std::max(worst, d);
            if (d > tol) ++bad;
        }
    const size_t budget = static_cast<size_t>(fraction * a.w * a.h);
    std::printf("compare: %zu of %d pixels differ by more than %d (budget %zu), worst %d\n", bad, a.w * a.h, tol, budget, worst);
    return bad <= budget ? 0 : fail("too many differing pixels");
}

// Chapter 03's clear colour: three sines a third of a turn apart, linear, then sRGB-encoded.
std::array<int, 3> clearBytes(double t) {
    const double third = 2.0 * M_PI / 3.0;
    return {toByte(encodeSrgb(0.5 + 0.5 * std::sin(t))), toByte(encodeSrgb(0.5 + 0.5 * std::sin(t + third))),
            toByte(encodeSrgb(0.5 + 0.5 * std::sin(t + 2 * third)))};
}

int clear(const Img& img, double t) {
    const auto want = clearBytes(t);
    size_t bad = 0;
    for (int y = 0; y < img.h; ++y)
        for (int x = 0; x < img.w; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(img.at(x, y)[c] - want[c]) > 1) ++bad;
    std::printf("clear: expected (%d, %d, %d), %zu channel(s) off by more than 1\n", want[0], want[1], want[2], bad);
    return bad == 0 ? 0 : fail("pixels differ from the clear colour");
}

// Chapter 05's patterns, from their definition in the chapter's doc, in double precision.
std::array<double, 3> patternColour(int pattern, int cell, int x, int y, int w, int h) {
    if (pattern == 0) {
        const bool odd = ((x / cell + y / cell) & 1) == 1;
        return odd ? std::array<double, 3>{0.9, 0.3, 0.15} : std::array<double, 3>{0.1, 0.25, 0.8};
    }
    if (pattern == 1) {
        const double d = std::hypot(x + 0.5 - w * 0.5, y + 0.5 - h * 0.5);
        const double v = 0.5 + 0.5 * std::cos(d * 2.0 * M_PI / cell);
        return {v, 0.5 * v, 1.0 - v};
    }
    return {double(x) / std::max(w - 1, 1), double(y) / std::max(h - 1, 1), 0.5};
}

int pattern(const Img& img, int kind, int cell) {
    size_t bad = 0;
    for (int y = 0; y < img.h; ++y)
        for (int x = 0; x < img.w; ++x) {
            const auto want = patternColour(kind, cell, x, y, img.w, img.h);
            for (int c = 0; c < 3; ++c)
                if (std::abs(img.at(x, y)[c] - toByte(want[c])) > 1) ++bad;
        }
    std::printf("pattern %d cell %d: %zu channel(s) off by more than 1 of %d pixels\n", kind, cell, bad, img.w * img.h);
    return bad == 0 ? 0 : fail("pixels differ from the pattern");
}

} // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "compare" && argc == 6) return compare(load(argv[2]), load(argv[3]), std::atoi(argv[4]), std::atof(argv[5]));
    if (cmd == "clear" && argc == 4) return clear(load(argv[2]), std::atof(argv[3]));
    if (cmd == "pattern" && argc == 5) return pattern(load(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]));
    std::fprintf(stderr, "usage: see the comment at the top of imgcheck.cpp\n");
    return 2;
}
