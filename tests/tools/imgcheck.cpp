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

// Chapter 06's triangle in pixel coordinates (NDC (0,-0.6), (0.6,0.6), (-0.6,0.6); +Y down),
// vertex colours red, green, blue, background linear 0.1.
struct Tri {
    double x[3], y[3];
    Tri(int w, int h) {
        const double nx[3] = {0.0, 0.6, -0.6}, ny[3] = {-0.6, 0.6, 0.6};
        for (int i = 0; i < 3; ++i) x[i] = (nx[i] + 1) * 0.5 * w, y[i] = (ny[i] + 1) * 0.5 * h;
    }
    // Barycentrics of point (px, py) and its distance in pixels to the nearest edge line.
    void at(double px, double py, double l[3], double& edgeDist) const {
        const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
        edgeDist = 1e9;
        for (int i = 0; i < 3; ++i) {
            const int a = (i + 1) % 3, b = (i + 2) % 3;
            const double e = (x[b] - x[a]) * (py - y[a]) - (y[b] - y[a]) * (px - x[a]);
            l[i] = e / area;
            edgeDist = std::min(edgeDist, std::abs(e) / std::hypot(x[b] - x[a], y[b] - y[a]));
        }
    }
    double area() const { return std::abs((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0])) / 2; }
};

int triangle(const Img& img) {
    const Tri t(img.w, img.h);
    const int bg = toByte(encodeSrgb(0.1));
    size_t insideBad = 0, outsideBad = 0, covered = 0, insideChecked = 0;
    for (int y = 0; y < img.h; ++y)
        for (int x = 0; x < img.w; ++x) {
            const unsigned char* p = img.at(x, y);
            const bool isBg = std::abs(p[0] - bg) <= 1 && std::abs(p[1] - bg) <= 1 && std::abs(p[2] - bg) <= 1;
            if (!isBg) ++covered;
            double l[3], d;
            t.at(x + 0.5, y + 0.5, l, d);
            const bool inside = l[0] > 0 && l[1] > 0 && l[2] > 0;
            if (d < 1.5) continue; // edge pixels: coverage depends on the rasterizer's rules
            if (inside) {
                ++insideChecked;
                for (int c = 0; c < 3; ++c)
                    if (std::abs(p[c] - toByte(encodeSrgb(l[c]))) > 2) { ++insideBad; break; }
            } else if (!isBg) {
                ++outsideBad;
            }
        }
    const double area = t.area();
    const double areaError = std::abs(double(covered) - area) / area;
    std::printf("triangle: %zu interior pixels checked, %zu wrong; %zu outside pixels not background; covered %zu vs analytic %.1f (%.3f%%)\n",
                insideChecked, insideBad, outsideBad, covered, area, 100 * areaError);
    if (insideChecked == 0 || insideBad || outsideBad) return fail("triangle pixels differ from the barycentric interpolation");
    return areaError <= 0.01 ? 0 : fail("covered area differs from the analytic area by more than 1%");
}

int msaa(const Img& one, const Img& four) {
    if (one.w != four.w || one.h != four.h) return fail("sizes differ");
    const Tri t(one.w, one.h);
    size_t interiorDiff = 0, edgeDiff = 0;
    for (int y = 0; y < one.h; ++y)
        for (int x = 0; x < one.w; ++x) {
            int diff = 0;
            for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(one.at(x, y)[c] - four.at(x, y)[c]));
            double l[3], d;
            t.at(x + 0.5, y + 0.5, l, d);
            if (d >= 1.5 && diff > 2) ++interiorDiff;
            if (d < 1.5 && diff > 2) ++edgeDiff;
        }
    std::printf("msaa: %zu edge pixels differ, %zu pixels away from edges differ\n", edgeDiff, interiorDiff);
    if (interiorDiff) return fail("4x differs from 1x away from the edges");
    return edgeDiff > 0 ? 0 : fail("4x does not differ from 1x at the edges: no multisampling happened");
}

} // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "compare" && argc == 6) return compare(load(argv[2]), load(argv[3]), std::atoi(argv[4]), std::atof(argv[5]));
    if (cmd == "clear" && argc == 4) return clear(load(argv[2]), std::atof(argv[3]));
    if (cmd == "pattern" && argc == 5) return pattern(load(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]));
    if (cmd == "triangle" && argc == 3) return triangle(load(argv[2]));
    if (cmd == "msaa" && argc == 4) return msaa(load(argv[2]), load(argv[3]));
    std::fprintf(stderr, "usage: see the comment at the top of imgcheck.cpp\n");
    return 2;
}
