// The reference of chapter 10's ACES tone maps: the Academy's reference rendering transform (RRT)
// and its sRGB output transform (ODT, 100 nits, dim surround), ACES 1.0, in double, written from
// the transforms' definitions (the glow and red modifiers, the segmented-spline tone scales, the
// surround and saturation compensations, the colour matrices computed from the primaries and a
// Bradford adaptation); and, beside it, the two fits the renderer uses, also in double.
//
//   tonemap_reference --self-check
//   tonemap_reference --published tests/data/aces_published.csv
//   tonemap_reference --curves OUT.csv
//   tonemap_reference HDR.pfm IMAGE.png EXPOSURE --against aces|filmic|fitted|reinhard|neutral|clamp [--max-step N]
//                     [--write REF.pfm] [--write-image IMAGE.pfm]
//
// HDR.pfm is chapter 10's --output-float (linear Rec. 709 radiance, before exposure) and IMAGE.png
// its tone-mapped output. The image is compared, in sRGB code values, with the same HDR image
// through: `aces`, the reference transforms applied to EXPOSURE x / 0.6 (the exposure that
// Narkowicz's curve states it has built in, and that the renderer's aces-fitted divides by);
// `filmic`, Narkowicz's curve in double; `fitted`, Hill's fit in double; `reinhard`, `neutral` (Khronos
// PBR Neutral) and `clamp` (--tonemap none) the same in double. It prints the RMSE and the
// largest difference in 8-bit steps; --max-step fails (exit 1) when the largest is above N.
// --write stores the reference's code values as a PFM, and --write-image the image's (its 8-bit
// values / 255), for the accuracy benchmark.
//
// --curves: a grey and a pure red from 10^-3 to 10^2 (log-spaced, before the exposure of 1 / 0.6)
// through the three, as sRGB code values: columns x, then reference, filmic and fitted for the
// grey, then the same three for the red's red and green channels.
//
// --self-check: the points the transforms are designed to pass through, worked out by hand from
// their definitions (18% grey to 4.8 nits in the RRT and 4.8 nits in the ODT, hence sRGB code
// value 0.355954), and greys staying grey through every matrix.
#include "../tools/pfm.hpp"
#include "../tools/tone_curves.hpp"
#include "error.hpp"
#include "image_io.hpp"

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace {

using V3 = std::array<double, 3>;
using M3 = std::array<V3, 3>; // rows; a matrix acts on a column vector: out = M * in

V3 operator*(const M3& m, const V3& v) {
    V3 r{};
    for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
    return r;
}
M3 operator*(const M3& a, const M3& b) {
    M3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    return r;
}
M3 inverse(const M3& m) {
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    M3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, d = (i + 2) % 3;
            r[i][j] = (m[a][c] * m[b][d] - m[a][d] * m[b][c]) / det; // the cofactor, transposed
        }
    return r;
}

struct Primaries {
    double r[2], g[2], b[2], white[2];
};
const Primaries kAp0{{0.7347, 0.2653}, {0.0, 1.0}, {0.0001, -0.077}, {0.32168, 0.33767}};
const Primaries kAp1{{0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, {0.32168, 0.33767}};
const Primaries kRec709{{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, {0.3127, 0.3290}};

V3 xyToXyz(const double xy[2]) { // Y = 1
    return {xy[0] / xy[1], 1.0, (1.0 - xy[0] - xy[1]) / xy[1]};
}

// RGB to XYZ: the primaries' XYZ as columns, each scaled so that RGB (1, 1, 1) is the white with Y = 1.
M3 rgbToXyz(const Primaries& p) {
    const V3 r = xyToXyz(p.r), g = xyToXyz(p.g), b = xyToXyz(p.b);
    const M3 columns{{{r[0], g[0], b[0]}, {r[1], g[1], b[1]}, {r[2], g[2], b[2]}}};
    const V3 s = inverse(columns) * xyToXyz(p.white);
    M3 m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[i][j] = columns[i][j] * s[j];
    return m;
}

// A von Kries adaptation in Bradford's cone space from one white to another.
M3 bradford(const double from[2], const double to[2]) {
    const M3 cone{{{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};
    const V3 a = cone * xyToXyz(from), b = cone * xyToXyz(to);
    const M3 scale{{{b[0] / a[0], 0, 0}, {0, b[1] / a[1], 0}, {0, 0, b[2] / a[2]}}};
    return inverse(cone) * scale * cone;
}

struct Matrices {
    M3 ap0ToXyz = rgbToXyz(kAp0), ap1ToXyz = rgbToXyz(kAp1), rec709ToXyz = rgbToXyz(kRec709);
    M3 xyzToAp0 = inverse(ap0ToXyz), xyzToAp1 = inverse(ap1ToXyz), xyzToRec709 = inverse(rec709ToXyz);
    M3 ap0ToAp1 = xyzToAp1 * ap0ToXyz, ap1ToAp0 = xyzToAp0 * ap1ToXyz;
    M3 d65ToD60 = bradford(kRec709.white, kAp0.white), d60ToD65 = bradford(kAp0.white, kRec709.white);
    V3 ap1Luminance = ap1ToXyz[1];
};
const Matrices& matrices() {
    static const Matrices m;
    return m;
}

// Each channel pulled toward the luminance: sat 1 changes nothing, 0 gives grey.
V3 saturate(const V3& rgb, double sat) {
    const V3& w = matrices().ap1Luminance;
    const double y = w[0] * rgb[0] + w[1] * rgb[1] + w[2] * rgb[2];
    return {sat * rgb[0] + (1 - sat) * y, sat * rgb[1] + (1 - sat) * y, sat * rgb[2] + (1 - sat) * y};
}

// The segmented-spline tone scales: in log10-log10, a quadratic B-spline through knots spaced evenly
// between the minimum and middle points and between the middle and maximum points, lines beyond.
struct Spline {
    const double* low;  // knotsPerHalf + 2 coefficients
    const double* high; // likewise
    int knots;          // per half
    double minX, minY, midX, maxX, maxY, slopeLow, slopeHigh;
};

double evaluate(const Spline& s, double x) {
    const double logx = std::log10(std::max(x, 5.96046448e-8)), lmin = std::log10(s.minX), lmid = std::log10(s.midX),
                 lmax = std::log10(s.maxX);
    double logy;
    if (logx <= lmin) {
        logy = std::log10(s.minY) + s.slopeLow * (logx - lmin);
    } else if (logx >= lmax) {
        logy = std::log10(s.maxY) + s.slopeHigh * (logx - lmax);
    } else {
        const bool lower = logx < lmid;
        const double* c = lower ? s.low : s.high;
        const double coord = (s.knots - 1) * (lower ? (logx - lmin) / (lmid - lmin) : (logx - lmid) / (lmax - lmid));
        const int j = int(coord);
        const double t = coord - j;
        // The quadratic B-spline's basis: (c0 - 2 c1 + c2)/2 t^2 + (c1 - c0) t + (c0 + c1)/2.
        logy = 0.5 * (c[j] - 2 * c[j + 1] + c[j + 2]) * t * t + (c[j + 1] - c[j]) * t + 0.5 * (c[j] + c[j + 1]);
    }
    return std::pow(10.0, logy);
}

const double kRrtLow[6] = {-4.0, -4.0, -3.1573765773, -0.4852499958, 1.8477324706, 1.8477324706};
const double kRrtHigh[6] = {-0.7185482425, 2.0810307172, 3.6681241237, 4.0, 4.0, 4.0};
const Spline kRrt{kRrtLow, kRrtHigh, 4, 0.18 * std::pow(2.0, -15), 1e-4, 0.18, 0.18 * std::pow(2.0, 18), 1e4, 0.0, 0.0};

const double kOdtLow[10] = {-1.6989700043, -1.6989700043, -1.4779,      -1.2291,      -0.8648,
                            -0.448,        0.00518,       0.4511080334, 0.9113744414, 0.9113744414};
const double kOdtHigh[10] = {0.5154386965, 0.8470437783, 1.1358,       1.3802,       1.5197,
                             1.5985,       1.6467,       1.6746091357, 1.6878733390, 1.6878733390};
const Spline& odtSpline() { // the 48-nit cinema tone scale; its x points are the RRT's outputs
    static const Spline s{kOdtLow,
                          kOdtHigh,
                          8,
                          evaluate(kRrt, 0.18 * std::pow(2.0, -6.5)),
                          0.02,
                          evaluate(kRrt, 0.18),
                          evaluate(kRrt, 0.18 * std::pow(2.0, 6.5)),
                          48.0,
                          0.0,
                          0.04};
    return s;
}

// The RRT: ACES (AP0, linear) to the output colour encoding (OCES).
V3 rrt(V3 aces) {
    const Matrices& m = matrices();
    const double hi = std::max({aces[0], aces[1], aces[2]}), lo = std::min({aces[0], aces[1], aces[2]});
    const double saturation = (std::max(hi, 1e-10) - std::max(lo, 1e-10)) / std::max(hi, 1e-2);
    // Glow: dark saturated colours are lifted a little (5% at most, below luminance-proxy 0.08).
    const double chroma = std::sqrt(
        std::max(0.0, aces[2] * (aces[2] - aces[1]) + aces[1] * (aces[1] - aces[0]) + aces[0] * (aces[0] - aces[2])));
    const double yc = (aces[0] + aces[1] + aces[2] + 1.75 * chroma) / 3.0;
    const double sx = (saturation - 0.4) / 0.2, st = std::max(1.0 - std::fabs(sx / 2.0), 0.0);
    const double shaped = (1.0 + (sx > 0 ? 1.0 : sx < 0 ? -1.0 : 0.0) * (1.0 - st * st)) / 2.0;
    const double gain = 0.05 * shaped;
    const double glow = yc <= 2.0 / 3.0 * 0.08 ? gain : yc >= 2.0 * 0.08 ? 0.0 : gain * (0.08 / yc - 0.5);
    for (double& c : aces) c *= 1.0 + glow;
    // Red modifier: reds (hue within 67.5 degrees of 0) are pulled toward 0.03, by 18% at most.
    if (!(aces[0] == aces[1] && aces[1] == aces[2])) {
        // The hue angle in degrees, in (-180, 180]: already centred on red.
        const double hue =
            std::atan2(std::sqrt(3.0) * (aces[1] - aces[2]), 2 * aces[0] - aces[1] - aces[2]) * 180.0 / M_PI;
        const double width = 135.0;
        double weight = 0.0;
        if (hue > -width / 2 && hue < width / 2) { // a uniform cubic B-spline over five knots, peak 1
            const double coord = (hue + width / 2) * 4.0 / width;
            const int j = int(coord);
            const double t = coord - j;
            const double b[4] = {t * t * t / 6, (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6,
                                 (3 * t * t * t - 6 * t * t + 4) / 6, (1 - t) * (1 - t) * (1 - t) / 6};
            weight = b[j] * 1.5;
        }
        aces[0] += weight * saturation * (0.03 - aces[0]) * (1.0 - 0.82);
    }
    for (double& c : aces) c = std::max(c, 0.0);
    V3 rgb = m.ap0ToAp1 * aces;
    for (double& c : rgb) c = std::clamp(c, 0.0, 65504.0);
    rgb = saturate(rgb, 0.96);
    for (double& c : rgb) c = evaluate(kRrt, c);
    return m.ap1ToAp0 * rgb;
}

// The ODT (100 nits, dim surround) up to the display's linear Rec. 709 values, before the clamp
// to [0, 1] and the encoding.
V3 odtLinear(const V3& oces) {
    const Matrices& m = matrices();
    V3 rgb = m.ap0ToAp1 * oces;
    for (double& c : rgb) c = (evaluate(odtSpline(), c) - 0.02) / (48.0 - 0.02); // luminance to linear code value
    // Dim surround: the luminance raised to 0.9811, the chromaticity kept.
    V3 xyz = m.ap1ToXyz * rgb;
    const double sum = xyz[0] + xyz[1] + xyz[2] == 0.0 ? 1e-10 : xyz[0] + xyz[1] + xyz[2];
    const double x = xyz[0] / sum, y = xyz[1] / sum, Y = std::pow(std::max(xyz[1], 0.0), 0.9811);
    xyz = {x * Y / std::max(y, 1e-10), Y, (1.0 - x - y) * Y / std::max(y, 1e-10)};
    rgb = saturate(m.xyzToAp1 * xyz, 0.93);
    return m.xyzToRec709 * (m.d60ToD65 * (m.ap1ToXyz * rgb));
}

// The sRGB ODT (100 nits, dim surround): OCES to sRGB code values in [0, 1].
V3 odtSrgb(const V3& oces) {
    V3 display = odtLinear(oces);
    // The monitor curve with gamma 2.4 and offset 0.055, IEC 61966-2-1's encoding.
    const double gamma = 2.4, offset = 0.055;
    const double knee = std::pow(offset * gamma / ((gamma - 1.0) * (1.0 + offset)), gamma);
    const double slope = std::pow((gamma - 1.0) / offset, gamma - 1.0) * std::pow((1.0 + offset) / gamma, gamma);
    for (double& c : display) {
        c = std::clamp(c, 0.0, 1.0);
        c = c >= knee ? (1.0 + offset) * std::pow(c, 1.0 / gamma) - offset : c * slope;
    }
    return display;
}

// Linear Rec. 709 (D65) to ACES (AP0, D60).
V3 fromRec709(const V3& rgb) {
    const Matrices& m = matrices();
    return m.xyzToAp0 * (m.d65ToD60 * (m.rec709ToXyz * rgb));
}

V3 filmic(const V3& rgb) { // Narkowicz's curve, per channel
    return {vkt::test::srgbEncode(vkt::test::acesFilmic(rgb[0])), vkt::test::srgbEncode(vkt::test::acesFilmic(rgb[1])),
            vkt::test::srgbEncode(vkt::test::acesFilmic(rgb[2]))};
}

V3 fitted(const V3& rgb) { // Hill's fit
    const V3 linear = vkt::test::acesFitted(rgb);
    return {vkt::test::srgbEncode(linear[0]), vkt::test::srgbEncode(linear[1]), vkt::test::srgbEncode(linear[2])};
}

V3 reinhardCurve(const V3& rgb) { // x / (1 + x), per channel
    return {vkt::test::srgbEncode(vkt::test::reinhard(rgb[0])), vkt::test::srgbEncode(vkt::test::reinhard(rgb[1])),
            vkt::test::srgbEncode(vkt::test::reinhard(rgb[2]))};
}

V3 neutral(const V3& rgb) { // Khronos PBR Neutral
    const V3 linear = vkt::test::pbrNeutral(rgb);
    return {vkt::test::srgbEncode(linear[0]), vkt::test::srgbEncode(linear[1]), vkt::test::srgbEncode(linear[2])};
}

V3 clampOnly(const V3& rgb) { // --tonemap none: the exposed value clamped to [0, 1]
    return {vkt::test::srgbEncode(rgb[0]), vkt::test::srgbEncode(rgb[1]), vkt::test::srgbEncode(rgb[2])};
}

V3 aces(const V3& rgb) { // the reference, at the exposure the fits assume
    return odtSrgb(rrt(fromRec709({rgb[0] / 0.6, rgb[1] / 0.6, rgb[2] / 0.6})));
}

// The reference against values others published (tests/data/aces_published.csv): the Academy's
// CTL through a LUT of the ACES 1.0 OCIO config (B), and OpenColorIO's unit test (A). B's code
// values are printed to 6 significant digits from a float32 evaluation: each must match, in linear
// light, to half a unit of its last digit (carried through the 2.4 power) plus the float32
// evaluation's own error, which for about 20 matrix and
// spline stages of 4 ULP each, with the cancellation of the matrices (a factor of up to 3 for a
// colour far outside the gamut), is 20 x 4 x 3 x 2^-24 = 1.4e-5. A's must match to its test's
// own tolerance, 1e-6.
int published(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "r");
    if (!f) throw vkt::Error(path + ": cannot open");
    char line[512];
    int rows = 0, failures = 0;
    double worst = 0.0;
    while (std::fgets(line, sizeof line, f)) {
        if (line[0] == '#' || !std::strncmp(line, "source,", 7)) continue;
        char source = 0;
        double in[3], out[3];
        char printed[3][32];
        if (std::sscanf(line, "%c,%lf,%lf,%lf,%31[^,],%31[^,],%31[^,\n]", &source, &in[0], &in[1], &in[2], printed[0],
                        printed[1], printed[2]) != 7)
            throw vkt::Error(path + ": a row that does not read as source,in,in,in,out,out,out: " + line);
        for (int c = 0; c < 3; ++c) out[c] = std::atof(printed[c]);
        V3 got{};
        double tolerance[3];
        if (source == 'B') {
            const V3 ap0{0.18 * std::pow(2.0, -6.5 + 13.0 * in[0] / 32.0),
                         0.18 * std::pow(2.0, -6.5 + 13.0 * in[1] / 32.0),
                         0.18 * std::pow(2.0, -6.5 + 13.0 * in[2] / 32.0)};
            got = odtLinear(rrt(ap0));
            // Compared in linear light, where the float32 budget is worked out: the published code
            // value V is L^(1/2.4), so half a unit of its last printed digit, dV, is 2.4 V^1.4 dV in
            // L. "0" is exact (clamped); "1" has six significant digits.
            for (int c = 0; c < 3; ++c) {
                got[c] = std::clamp(got[c], 0.0, 1.0);
                const char* dot = std::strchr(printed[c], '.');
                const double dV = dot             ? 0.5 * std::pow(10.0, -double(std::strlen(dot + 1)))
                                  : out[c] == 0.0 ? 0.0
                                                  : 5e-6;
                tolerance[c] = 2.4 * std::pow(out[c], 1.4) * dV + 1.4e-5;
                out[c] = std::pow(out[c], 2.4);
            }
        } else if (source == 'A') {
            got = matrices().rec709ToXyz * odtLinear(rrt({in[0], in[1], in[2]}));
            for (double& t : tolerance) t = 1e-6;
        } else {
            throw vkt::Error(path + ": unknown source " + std::string(1, source));
        }
        bool ok = true;
        for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::fabs(got[c] - out[c]) / tolerance[c]);
            ok = ok && std::fabs(got[c] - out[c]) <= tolerance[c];
        }
        if (!ok) {
            std::printf("FAILED: %c (%g %g %g): %.7f %.7f %.7f, published %s %s %s\n", source, in[0], in[1], in[2],
                        got[0], got[1], got[2], printed[0], printed[1], printed[2]);
            ++failures;
        }
        ++rows;
    }
    std::fclose(f);
    std::printf(
        "%d published values (%s): %d outside their tolerance; the largest difference is %.2f of its tolerance\n", rows,
        path.c_str(), failures, worst);
    if (rows < 30) throw vkt::Error(path + ": fewer than 30 published values");
    return failures ? 1 : 0;
}

int selfCheck() {
    int failures = 0;
    auto expect = [&](const char* what, double got, double want, double tolerance) {
        const bool ok = std::fabs(got - want) <= tolerance;
        std::printf("%-58s %.6f (expected %.6f +- %g)%s\n", what, got, want, tolerance, ok ? "" : "  FAILED");
        failures += ok ? 0 : 1;
    };
    const V3 grey = rrt({0.18, 0.18, 0.18});
    expect("RRT: 18% grey to 4.8 (the spline's middle point)", grey[0], 4.8, 1e-9);
    expect("RRT: grey stays grey (green - red)", grey[1] - grey[0], 0.0, 1e-12);
    expect("ODT tone scale: 4.8 to 4.8 nits (its middle point)", evaluate(odtSpline(), 4.8), 4.8, 1e-9);
    const V3 out = odtSrgb(grey);
    // (4.8 - 0.02) / 47.98 = 0.099625, ^0.9811 = 0.104064, encoded: 1.055 x ^(1/2.4) - 0.055 = 0.355954.
    expect("RRT + ODT: 18% grey to sRGB code value", out[1], 0.355954, 2e-6);
    expect("RRT + ODT: grey stays grey (blue - red)", out[2] - out[0], 0.0, 1e-9);
    const V3 d65 = fromRec709({1.0, 1.0, 1.0});
    expect("Rec. 709 white to ACES white (red - blue)", d65[0] - d65[2], 0.0, 1e-9);
    expect("Rec. 709 white keeps its luminance in ACES", (matrices().ap0ToXyz * d65)[1], 1.0, 1e-9);
    std::printf("%s\n", failures ? "self-check FAILED" : "self-check ok");
    return failures ? 1 : 0;
}

int curves(const std::string& path) {
    std::string csv = "x,grey_aces,grey_filmic,grey_fitted,red_r_aces,red_r_filmic,red_r_fitted,red_g_aces,"
                      "red_g_filmic,red_g_fitted\n";
    for (int i = 0; i <= 250; ++i) {
        const double x = std::pow(10.0, -3.0 + 5.0 * i / 250.0);
        const V3 grey{x, x, x}, red{x, 0.0, 0.0};
        const V3 g[3] = {aces(grey), filmic(grey), fitted(grey)}, r[3] = {aces(red), filmic(red), fitted(red)};
        char line[256];
        std::snprintf(line, sizeof line, "%.6g,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", x, g[0][1], g[1][1],
                      g[2][1], r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1]);
        csv += line;
    }
    vkt::writeFileAtomically(path, csv);
    return 0;
}

int compare(int argc, char** argv) {
    const std::string hdrPath = argv[1], pngPath = argv[2];
    const double exposure = std::atof(argv[3]);
    std::string against, writePath, writeImagePath;
    double maxStep = std::numeric_limits<double>::infinity();
    if ((argc - 4) % 2 != 0) throw vkt::Error(std::string("a value is missing after ") + argv[argc - 1]);
    for (int i = 4; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--against"))
            against = argv[i + 1];
        else if (!std::strcmp(argv[i], "--max-step"))
            maxStep = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--write"))
            writePath = argv[i + 1];
        else if (!std::strcmp(argv[i], "--write-image"))
            writeImagePath = argv[i + 1];
        else
            throw vkt::Error(std::string("unknown argument ") + argv[i]);
    }
    using ToneMapFunction = V3 (*)(const V3&);
    const ToneMapFunction reference = against == "aces"       ? aces
                                      : against == "filmic"   ? filmic
                                      : against == "fitted"   ? fitted
                                      : against == "reinhard" ? reinhardCurve
                                      : against == "neutral"  ? neutral
                                      : against == "clamp"    ? clampOnly
                                                              : nullptr;
    if (!reference || !(exposure > 0))
        throw vkt::Error("expected --against aces|filmic|fitted|reinhard|neutral|clamp and a positive exposure");
    const vkt::FloatImage hdr = vkt::test::readPfm(hdrPath);
    int w = 0, h = 0, n = 0;
    unsigned char* png = stbi_load(pngPath.c_str(), &w, &h, &n, 3);
    if (!png) throw vkt::Error(pngPath + ": not an image (" + stbi_failure_reason() + ")");
    if (uint32_t(w) != hdr.width || uint32_t(h) != hdr.height) {
        stbi_image_free(png);
        throw vkt::Error(pngPath + ": not the size of " + hdrPath);
    }
    double sum = 0.0, worst = 0.0;
    std::vector<float> written, image;
    for (size_t p = 0; p < size_t(w) * size_t(h); ++p) {
        const V3 in{double(hdr.rgb[3 * p]) * exposure, double(hdr.rgb[3 * p + 1]) * exposure,
                    double(hdr.rgb[3 * p + 2]) * exposure};
        const V3 ref = reference(in);
        for (int c = 0; c < 3; ++c) {
            const double d = png[3 * p + c] / 255.0 - ref[c];
            sum += d * d;
            worst = std::max(worst, std::fabs(d) * 255.0);
            written.push_back(float(ref[c]));
            image.push_back(float(png[3 * p + c]) / 255.0f);
        }
    }
    stbi_image_free(png);
    const double rmse = std::sqrt(sum / (3.0 * w * h));
    std::printf("%s against %s in double: RMSE %.5f in code values, largest difference %.2f steps of 1/255\n",
                pngPath.c_str(), against.c_str(), rmse, worst);
    std::vector<vkt::OutputFile> files;
    if (!writePath.empty()) files.push_back({writePath, vkt::encodePfm(hdr.width, hdr.height, written)});
    if (!writeImagePath.empty()) files.push_back({writeImagePath, vkt::encodePfm(hdr.width, hdr.height, image)});
    vkt::writeFiles(files);
    if (worst > maxStep) {
        std::printf("FAILED: more than %.2f steps\n", maxStep);
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        if (argc == 2 && !std::strcmp(argv[1], "--self-check")) return selfCheck();
        if (argc == 3 && !std::strcmp(argv[1], "--published")) return published(argv[2]);
        if (argc == 3 && !std::strcmp(argv[1], "--curves")) return curves(argv[2]);
        if (argc >= 6) return compare(argc, argv);
        std::fprintf(stderr,
                     "usage: tonemap_reference --self-check | --curves OUT.csv | HDR.pfm IMAGE.png EXPOSURE --against "
                     "aces|filmic|fitted [--max-step N] [--write REF.pfm] [--write-image IMAGE.pfm]\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tonemap_reference: %s\n", e.what());
        return 1;
    }
}
