// imgcheck: the analytic oracles of the rendering chapters, computed in double precision on the CPU
// from each chapter's documented formula, independent of the code under test.
//
//   imgcheck compare A.png B.png TOL FRACTION   at most FRACTION of pixels differ by more than TOL
//   imgcheck clear IMG.png SECONDS              chapters 03/04: every pixel is the clear colour
//   imgcheck clearpfm IMG.pfm SECONDS           the same for --output-float: linear floats, finite
//   imgcheck pattern IMG.png PATTERN CELL       chapter 05: every pixel is the compute pattern
//   imgcheck triangle IMG.png                   chapter 06: interior, outside and area of the triangle
//   imgcheck differ A.png B.png TOL FRACTION    at least FRACTION of pixels differ by more than TOL
//   imgcheck mips DIR LEVELS                    chapter 08: each DIR/mipN.png is the 2x2 average of mipN-1
//   imgcheck coverage IMG.png FRACTION          at least FRACTION of pixels are not the background
//   imgcheck uniform IMG.png R G B              every pixel is this 8-bit colour (a tone map saturated)
//   imgcheck overlap IMG.png A|B                chapter 09: the nearer quad (A or B) fills the overlap
//   imgcheck sweep FILE.csv Z RATIO             chapter 09: at distance Z reverse-Z resolves RATIO x finer
//   imgcheck cube IMG.png SECONDS EXPOSURE      chapter 07: the cube covers the hull of its projected
//                                               corners, nothing outside it, and shows its front face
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
int toByte(double encoded) {
    return static_cast<int>(std::lround(std::clamp(encoded, 0.0, 1.0) * 255.0));
}

int fail(const std::string& what) {
    std::fprintf(stderr, "imgcheck: FAILED: %s\n", what.c_str());
    return 1;
}

int compare(const Img& a, const Img& b, int tol, double fraction) {
    if (a.w != b.w || a.h != b.h)
        return fail("sizes differ: " + std::to_string(a.w) + "x" + std::to_string(a.h) + " vs " + std::to_string(b.w) +
                    "x" + std::to_string(b.h));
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
    std::printf("compare: %zu of %d pixels differ by more than %d (budget %zu), worst %d\n", bad, a.w * a.h, tol,
                budget, worst);
    return bad <= budget ? 0 : fail("too many differing pixels");
}

int differ(const Img& a, const Img& b, int tol, double fraction) {
    if (a.w != b.w || a.h != b.h) return fail("sizes differ");
    size_t count = 0;
    for (int y = 0; y < a.h; ++y)
        for (int x = 0; x < a.w; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(a.at(x, y)[c] - b.at(x, y)[c]) > tol) {
                    ++count;
                    break;
                }
    std::printf("differ: %zu of %d pixels differ by more than %d (at least %.0f wanted)\n", count, a.w * a.h, tol,
                fraction * a.w * a.h);
    return count >= fraction * a.w * a.h ? 0 : fail("the images are too alike");
}

double decodeSrgb(int byte) {
    const double c = byte / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Chapter 08: level i is the box filter of level i-1, averaged in linear light (the images are
// sRGB), within 2 LSB after encoding.
int mips(const std::string& dir, int levels) {
    int worst = 0;
    for (int i = 1; i < levels; ++i) {
        const Img up = load((dir + "/mip" + std::to_string(i - 1) + ".png").c_str());
        const Img down = load((dir + "/mip" + std::to_string(i) + ".png").c_str());
        if (down.w != std::max(up.w / 2, 1) || down.h != std::max(up.h / 2, 1))
            return fail("level " + std::to_string(i) + " has the wrong size");
        for (int y = 0; y < down.h; ++y)
            for (int x = 0; x < down.w; ++x)
                for (int c = 0; c < 3; ++c) {
                    double sum = 0;
                    int n = 0;
                    for (int dy = 0; dy < 2; ++dy)
                        for (int dx = 0; dx < 2; ++dx) {
                            const int sx = std::min(2 * x + dx, up.w - 1), sy = std::min(2 * y + dy, up.h - 1);
                            sum += decodeSrgb(up.at(sx, sy)[c]);
                            ++n;
                        }
                    worst = std::max(worst, std::abs(down.at(x, y)[c] - toByte(encodeSrgb(sum / n))));
                }
    }
    std::printf("mips: %d levels, worst difference from the 2x2 linear average %d\n", levels, worst);
    return worst <= 2 ? 0 : fail("a mip level is not the 2x2 average of the level above");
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
                    if (std::abs(p[c] - toByte(encodeSrgb(l[c]))) > 2) {
                        ++insideBad;
                        break;
                    }
            } else if (!isBg) {
                ++outsideBad;
            }
        }
    const double area = t.area();
    const double areaError = std::abs(double(covered) - area) / area;
    std::printf("triangle: %zu interior pixels checked, %zu wrong; %zu outside pixels not background; covered %zu vs "
                "analytic %.1f (%.3f%%)\n",
                insideChecked, insideBad, outsideBad, covered, area, 100 * areaError);
    if (insideChecked == 0 || insideBad || outsideBad)
        return fail("triangle pixels differ from the barycentric interpolation");
    return areaError <= 0.01 ? 0 : fail("covered area differs from the analytic area by more than 1%");
}

// ---- chapter 07: the cube's transforms as its doc specifies them, in double precision ----
struct V3 {
    double x, y, z;
    V3 operator-(const V3& o) const { return {x - o.x, y - o.y, z - o.z}; }
    V3 operator*(double s) const { return {x * s, y * s, z * s}; }
};
double dot(const V3& a, const V3& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(const V3& a, const V3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 normalize(const V3& a) {
    return a * (1.0 / std::sqrt(dot(a, a)));
}

struct CubeCamera {
    double angle, w, h;
    V3 eye{0, 1.2, 3};
    V3 model(V3 p) const { // rotate 0.4 rad about X, then `angle` about Y
        const double c = std::cos(0.4), s = std::sin(0.4);
        p = {p.x, p.y * c - p.z * s, p.y * s + p.z * c};
        const double ca = std::cos(angle), sa = std::sin(angle);
        return {p.x * ca + p.z * sa, p.y, -p.x * sa + p.z * ca};
    }
    std::array<double, 2> pixel(const V3& world) const { // lookAt, perspective 50 deg, Vulkan viewport
        const V3 f = normalize(V3{0, 0, 0} - eye), side = normalize(cross(f, {0, 1, 0})), up = cross(side, f);
        const V3 d = world - eye;
        const double xv = dot(side, d), yv = dot(up, d), zv = -dot(f, d);
        const double focal = 1.0 / std::tan(50.0 * M_PI / 360.0);
        const double ndcX = focal / (w / h) * xv / -zv, ndcY = -focal * yv / -zv;
        return {(ndcX + 1) * 0.5 * w, (ndcY + 1) * 0.5 * h};
    }
};

int cube(const Img& img, double seconds, double exposure) {
    const CubeCamera cam{seconds * 0.9, double(img.w), double(img.h)};
    std::vector<std::array<double, 2>> pts;
    for (int i = 0; i < 8; ++i)
        pts.push_back(cam.pixel(cam.model({i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5})));
    // Convex hull (monotone chain), counter-clockwise in pixel coordinates.
    std::sort(pts.begin(), pts.end());
    std::vector<std::array<double, 2>> hull;
    auto turn = [](const auto& o, const auto& a, const auto& b) {
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    };
    for (int pass = 0; pass < 2; ++pass) {
        const size_t start = hull.size();
        for (const auto& p : pts) {
            while (hull.size() >= start + 2 && turn(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
            hull.push_back(p);
        }
        hull.pop_back();
        std::reverse(pts.begin(), pts.end());
    }
    // Signed distance to the hull: positive inside.
    auto inside = [&](double x, double y) {
        double d = 1e9;
        for (size_t i = 0; i < hull.size(); ++i) {
            const auto& a = hull[i];
            const auto& b = hull[(i + 1) % hull.size()];
            d = std::min(d, turn(a, b, std::array<double, 2>{x, y}) / std::hypot(b[0] - a[0], b[1] - a[1]));
        }
        return d;
    };
    const int bg = toByte(encodeSrgb(0.1));
    size_t holes = 0, spill = 0, inner = 0;
    for (int y = 0; y < img.h; ++y)
        for (int x = 0; x < img.w; ++x) {
            const unsigned char* p = img.at(x, y);
            const bool isBg = std::abs(p[0] - bg) <= 1 && std::abs(p[1] - bg) <= 1 && std::abs(p[2] - bg) <= 1;
            const double d = inside(x + 0.5, y + 0.5);
            if (d > 1.5) {
                ++inner;
                if (isBg) ++holes;
            } else if (d < -1.5 && !isBg) {
                ++spill;
            }
        }
    // The face turned most towards the eye is drawn at its projected centre.
    const V3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const double colours[6][3] = {{0.9, 0.2, 0.2}, {0.2, 0.8, 0.8}, {0.2, 0.8, 0.2},
                                  {0.8, 0.2, 0.8}, {0.2, 0.3, 0.9}, {0.9, 0.8, 0.2}};
    int best = 0;
    double bestFacing = -2;
    for (int f = 0; f < 6; ++f) {
        const V3 centre = cam.model(normals[f] * 0.5), n = cam.model(normals[f]);
        const double facing = dot(n, normalize(cam.eye - centre));
        if (facing > bestFacing) bestFacing = facing, best = f;
    }
    const auto c = cam.pixel(cam.model(normals[best] * 0.5));
    const unsigned char* p = img.at(int(c[0]), int(c[1]));
    int faceErr = 0;
    for (int k = 0; k < 3; ++k)
        faceErr = std::max(faceErr, std::abs(p[k] - toByte(encodeSrgb(colours[best][k] * exposure))));
    std::printf("cube: hull of %zu corners; %zu of %zu interior pixels empty, %zu drawn outside; front face %d at "
                "(%.0f, %.0f) off by %d\n",
                hull.size(), holes, inner, spill, best, c[0], c[1], faceErr);
    if (inner == 0 || holes || spill) return fail("the silhouette is not the convex hull of the projected corners");
    return faceErr <= 2 ? 0 : fail("the face turned towards the camera does not show its colour");
}

int coverage(const Img& img, double fraction) {
    const int bg = toByte(encodeSrgb(0.1));
    size_t drawn = 0;
    for (int y = 0; y < img.h; ++y)
        for (int x = 0; x < img.w; ++x) {
            const unsigned char* p = img.at(x, y);
            if (std::abs(p[0] - bg) > 1 || std::abs(p[1] - bg) > 1 || std::abs(p[2] - bg) > 1) ++drawn;
        }
    std::printf("coverage: %zu of %d pixels drawn (at least %.0f wanted)\n", drawn, img.w * img.h,
                fraction * img.w * img.h);
    return drawn >= fraction * img.w * img.h ? 0 : fail("too little was drawn");
}

int uniform(const Img& img, int r, int g, int b) {
    size_t other = 0;
    for (int y = 0; y < img.h; ++y)
        for (int x = 0; x < img.w; ++x) {
            const unsigned char* p = img.at(x, y);
            if (p[0] != r || p[1] != g || p[2] != b) {
                if (other++ == 0) std::printf("first other pixel: (%d, %d) is %d %d %d\n", x, y, p[0], p[1], p[2]);
            }
        }
    std::printf("uniform: %zu of %d pixels are not %d %d %d\n", other, img.w * img.h, r, g, b);
    return other == 0 ? 0 : fail("not every pixel is the expected colour");
}

// Chapter 09's overlap demo: quad A (red) covers NDC [-0.6,0.2]x[-0.5,0.3], quad B (green)
// [-0.2,0.6]x[-0.3,0.5]; `nearer` names the one in front. Pixels 1.5 px inside each region are checked.
int overlap(const Img& img, char nearer) {
    const int red[3] = {toByte(encodeSrgb(0.9)), toByte(encodeSrgb(0.1)), toByte(encodeSrgb(0.1))};
    const int green[3] = {toByte(encodeSrgb(0.1)), toByte(encodeSrgb(0.8)), toByte(encodeSrgb(0.1))};
    const int bg[3] = {toByte(encodeSrgb(0.1)), toByte(encodeSrgb(0.1)), toByte(encodeSrgb(0.1))};
    auto inRect = [&](double px, double py, double x0, double y0, double x1, double y1, double margin) {
        const double nx0 = (x0 + 1) / 2 * img.w, nx1 = (x1 + 1) / 2 * img.w, ny0 = (y0 + 1) / 2 * img.h,
                     ny1 = (y1 + 1) / 2 * img.h;
        return px > nx0 + margin && px < nx1 - margin && py > ny0 + margin && py < ny1 - margin;
    };
    auto nearRect = [&](double px, double py, double x0, double y0, double x1, double y1) {
        return inRect(px, py, x0, y0, x1, y1, -1.5) && !inRect(px, py, x0, y0, x1, y1, 1.5);
    };
    size_t bad = 0, checked = 0, overlapPixels = 0;
    for (int y = 0; y < img.h; ++y)
        for (int x = 0; x < img.w; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            if (nearRect(px, py, -0.6, -0.5, 0.2, 0.3) || nearRect(px, py, -0.2, -0.3, 0.6, 0.5)) continue; // edges
            const bool a = inRect(px, py, -0.6, -0.5, 0.2, 0.3, 0), b = inRect(px, py, -0.2, -0.3, 0.6, 0.5, 0);
            const int* want = (a && b) ? (nearer == 'A' ? red : green) : a ? red : b ? green : bg;
            overlapPixels += (a && b) ? 1 : 0;
            ++checked;
            for (int c = 0; c < 3; ++c)
                if (std::abs(img.at(x, y)[c] - want[c]) > 2) {
                    ++bad;
                    break;
                }
        }
    std::printf("overlap: %zu pixels checked (%zu in the overlap, %c in front), %zu wrong\n", checked, overlapPixels,
                nearer, bad);
    return bad == 0 && overlapPixels > 0 ? 0 : fail("the nearer quad does not win everywhere in the overlap");
}

// Chapter 09's depth sweep: the CSV's smallest resolved separations at distance z.
int sweep(const std::string& path, double z, double ratio) {
    FILE* f = std::fopen(path.c_str(), "r");
    if (!f) return fail("cannot read " + path);
    char line[256];
    double standard = 0, reverse = 0;
    while (std::fgets(line, sizeof line, f)) {
        char mode[32], format[32];
        double lz = 0, delta = 0, rel = 0;
        if (std::sscanf(line, "%31[^,],%31[^,],%lf,%lf,%lf", mode, format, &lz, &delta, &rel) == 5 && lz == z &&
            std::string(format) == "D32_SFLOAT") // reverse-Z's gain needs a float depth buffer
            (std::string(mode) == "standard" ? standard : reverse) = delta;
    }
    std::fclose(f);
    std::printf("sweep: at z = %g standard resolves %g, reverse-Z %g: %.0fx finer (at least %gx wanted)\n", z, standard,
                reverse, standard / reverse, ratio);
    if (!(standard > 0 && reverse > 0)) return fail("no measurement for z = " + std::to_string(z));
    return standard / reverse >= ratio ? 0 : fail("reverse-Z is not enough finer");
}

// --output-float of chapter 03: a PFM ("PF", width height, -1.0 for little-endian, rows bottom
// first) whose linear values are the clear colour within the 8-bit target's quantization.
int clearPfm(const char* path, double t) {
    FILE* f = std::fopen(path, "rb");
    if (!f) return fail(std::string("cannot read ") + path);
    char magic[3] = {};
    int w = 0, h = 0;
    double scale = 0;
    const bool header = std::fscanf(f, "%2s %d %d %lf", magic, &w, &h, &scale) == 4 && std::fgetc(f) == '\n';
    std::vector<float> data(size_t(std::max(w, 0)) * std::max(h, 0) * 3);
    const bool body = header && std::fread(data.data(), sizeof(float), data.size(), f) == data.size();
    std::fclose(f);
    if (!header || std::string(magic) != "PF" || scale >= 0 || !body)
        return fail("not a little-endian RGB PFM of the stated size");
    const double third = 2.0 * M_PI / 3.0;
    const double want[3] = {0.5 + 0.5 * std::sin(t), 0.5 + 0.5 * std::sin(t + third),
                            0.5 + 0.5 * std::sin(t + 2 * third)};
    double worst = 0;
    for (size_t i = 0; i < data.size(); ++i) {
        if (!std::isfinite(data[i])) return fail("a value is not finite");
        worst = std::max(worst, std::abs(double(data[i]) - want[i % 3]));
    }
    std::printf("clearpfm: %dx%d, worst linear error %.5f\n", w, h, worst);
    return worst <= 0.01 ? 0
                         : fail("the linear values differ from the clear colour"); // half an 8-bit step near 1 is 0.004
}

} // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "compare" && argc == 6)
        return compare(load(argv[2]), load(argv[3]), std::atoi(argv[4]), std::atof(argv[5]));
    if (cmd == "clearpfm" && argc == 4) return clearPfm(argv[2], std::atof(argv[3]));
    if (cmd == "clear" && argc == 4) return clear(load(argv[2]), std::atof(argv[3]));
    if (cmd == "pattern" && argc == 5) return pattern(load(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]));
    if (cmd == "triangle" && argc == 3) return triangle(load(argv[2]));
    if (cmd == "differ" && argc == 6)
        return differ(load(argv[2]), load(argv[3]), std::atoi(argv[4]), std::atof(argv[5]));
    if (cmd == "mips" && argc == 4) return mips(argv[2], std::atoi(argv[3]));
    if (cmd == "coverage" && argc == 4) return coverage(load(argv[2]), std::atof(argv[3]));
    if (cmd == "uniform" && argc == 6)
        return uniform(load(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
    if (cmd == "overlap" && argc == 4) return overlap(load(argv[2]), argv[3][0]);
    if (cmd == "sweep" && argc == 5) return sweep(argv[2], std::atof(argv[3]), std::atof(argv[4]));
    if (cmd == "cube" && argc == 5) return cube(load(argv[2]), std::atof(argv[3]), std::atof(argv[4]));
    std::fprintf(stderr, "usage: see the comment at the top of imgcheck.cpp\n");
    return 2;
}
