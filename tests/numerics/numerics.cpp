// The numerics harness: chapter 10's shading functions (shaders/include/brdf.glsl), run on the GPU
// over a grid of hard inputs, against a C++ double-precision reference written from the formulas.
//
//   numerics [--albedo FILE.csv] [--report FILE.md] [--validation MODE] [--device INDEX]
//
// Checks, each a vkt::Error (exit 1) when it fails:
// - every output of our functions is finite, over >= 10^4 inputs holding every edge;
// - each GPU value is within the bound that the Vulkan precision rules allow (see boundFor);
// - the directional albedo of the specular lobe (F = 1) is <= 1 + 1e-3 on a 32x32 grid of
//   (N.V, roughness), and matches the double-precision integration of the same estimator.
// - one step of each of chapter 11's particle integrators from >= 10^4 hard states is finite, or
//   non-finite only at the unsoftened attractor's centre (where the update gives a new birth) or
//   where the exact result overflows float, and within a bound derived like the shading's; the
//   closed form's (1 - e^(-kh)) / k is within 1e-5 of its value for k h from 1e-12 to 1e6.
// It also counts the NaN and Inf outputs of the guide's unguarded functions, and where they occur,
// and the error of the naive (1 - e^(-kh)) / k that the integrators' guard replaces.
#include "app.hpp"
#include "barriers.hpp"
#include "descriptors.hpp"
#include "device.hpp"
#include "error.hpp"
#include "image_io.hpp"
#include "instance.hpp"
#include "memory.hpp"
#include "shader.hpp"

#include "../particles/physics_reference.hpp"
#include "../tools/tone_curves.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

const vkt::ChapterInfo kTool{
    .name = "numerics",
    .summary = "Runs the shading functions over hard inputs on the GPU and checks them against a double reference.",
    .groups = vkt::kDeviceFlags,
    .extraFlags = {{"--albedo", "FILE.csv", "write the 32x32 directional-albedo grid (n_dot_v,roughness,albedo)"},
                   {"--report", "FILE.md", "write the counts and the worst errors as Markdown"},
                   vkt::kShaderDirFlag},
};

struct Sample {
    float n[4], v[4], l[4];
    float params[4]; // roughness, metallic, light distance, light intensity
};
static_assert(sizeof(Sample) == 64);

// ---- the reference, in double, from the formulas ----
struct D3 {
    double x, y, z;
};
D3 operator+(D3 a, D3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
D3 operator*(D3 a, double s) {
    return {a.x * s, a.y * s, a.z * s};
}
double dot(D3 a, D3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
D3 normalized(D3 v, D3 fallback) {
    const double l2 = dot(v, v);
    return l2 > 1e-30 ? v * (1.0 / std::sqrt(l2)) : fallback;
}
constexpr double kPi = 3.14159265358979323846;
const double kBase[3] = {0.9, 0.5, 0.1};

// D(h) = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2) with a = r^2 (Trowbridge-Reitz / GGX);
// G = G1(n.v) G1(n.l), G1(x) = x / (x (1 - k) + k), k = (r + 1)^2 / 8 (Schlick-GGX, analytic lights);
// F = F0 + (1 - F0) (1 - v.h)^5; diffuse = (1 - F)(1 - metallic) base / pi; all times n.l.
// The guards are the documented ones: r >= minRoughness (0.045 in float, 0.089 in fp16),
// n.v >= 1e-4, zero vectors replaced. `lobe`, where given, receives the specular lobe D G / (4 n.v n.l).
double referenceGreen(D3 N, D3 V, D3 L, double metallic, double perceptual, double dNV, double dNL, double dNH,
                      double dVH, double minRoughness = 0.045, double* lobe = nullptr, bool noHalfVector = false) {
    const D3 n = normalized(N, {0, 0, 1}), v = normalized(V, n), l = normalized(L, n);
    const D3 h = noHalfVector ? n : normalized(v + l, n); // as safeNormalize does for a zero v + l
    const double nl = std::clamp(dot(n, l) + dNL, 0.0, 1.0);
    if (lobe) *lobe = 0.0;
    if (nl == 0.0) return 0.0;
    const double nv = std::clamp(dot(n, v) + dNV, 1e-4, 1.0);
    const double nh = std::clamp(dot(n, h) + dNH, 0.0, 1.0);
    const double vh = std::clamp(dot(v, h) + dVH, 0.0, 1.0);
    const double r = std::clamp(perceptual, minRoughness, 1.0), a = r * r, a2 = a * a;
    const double d = nh * nh * (a2 - 1.0) + 1.0;
    const double D = a2 / (kPi * d * d);
    const double k = (r + 1.0) * (r + 1.0) / 8.0;
    const double nlg = std::max(nl, 1e-4);
    const double G = nv / (nv * (1.0 - k) + k) * (nlg / (nlg * (1.0 - k) + k));
    const double F0 = 0.04 + (kBase[1] - 0.04) * metallic;
    const double F = F0 + (1.0 - F0) * std::pow(1.0 - vh, 5.0);
    if (lobe) *lobe = D * G / (4.0 * nv * nlg);
    const double specular = F * D * G / (4.0 * nv * nlg);
    const double diffuse = (1.0 - F) * (1.0 - metallic) * kBase[1] / kPi;
    return (diffuse + specular) * nl;
}

// The bound a GPU value may differ by. The Vulkan specification's precision appendix allows, for
// fp32: +, -, * correctly rounded; 1/x and x/y 2.5 ULP; inversesqrt 2 ULP; clamp, min, max exact.
// A dot product of unit vectors (3 products, 2 sums) is then within 3 * 2^-24 of its exact value,
// and a normalization (inversesqrt and 3 products) adds about 3 ULP. So each cosine the shader
// uses may be off by about 8 * 2^-24 absolute; the bound propagates that through the formula by
// evaluating the reference at every corner of that interval, and adds 32 ULP of the result for
// the roughly 20 correctly rounded operations and 3 divisions that follow.
//
// fp16 has the same rules in units of its own ULP (2^-11), and more: the inputs are rounded to
// fp16 first (2^-11 relative in each component, so about 3 ULP more in each cosine, and 2^-11 in
// the roughness), and values below 2^-14 may be flushed to zero. So there each cosine may be off by
// 12 * 2^-11, the roughness by 2^-11 relative, and the result by 32 ULP plus 2^-14 absolute.
// And where V + L is so short (L nearly -V) that rounding can take it below safeNormalize's
// threshold, the half vector may be the fallback N instead: both are within the bound.
struct Precision {
    int bits;            // significand bits: 24 (float), 11 (fp16)
    double tinySquared;  // safeNormalize's threshold on a squared length
    double cosine;       // the cosines' error, in ULP
    bool roughness;      // the roughness input is rounded too
    double flush;        // values below this may be flushed to zero
    double minRoughness; // the roughness floor of that precision
};
constexpr Precision kFloat{24, 1e-30, 8.0, false, 1e-37, 0.045};
constexpr Precision kHalf{11, 6.2e-5, 12.0, true, 6.2e-5, 0.089};

double boundFor(D3 N, D3 V, D3 L, double metallic, double roughness, double value, const Precision& p = kFloat) {
    const double ulp = std::ldexp(1.0, -p.bits), delta = p.cosine * ulp;
    const D3 n = normalized(N, {0, 0, 1}), sum = normalized(V, n) + normalized(L, n);
    const double reach = std::sqrt(p.tinySquared) + 4.0 * ulp; // how short V + L may round to
    const bool ambiguous = dot(sum, sum) < reach * reach;
    double spread = 0.0;
    for (const bool fallback : {false, true}) {
        if (fallback && !ambiguous) break;
        for (int corner = 0; corner < (p.roughness ? 32 : 16); ++corner) {
            const double s[4] = {(corner & 1) ? delta : -delta, (corner & 2) ? delta : -delta,
                                 (corner & 4) ? delta : -delta, (corner & 8) ? delta : -delta};
            const double r = p.roughness ? roughness * ((corner & 16) ? 1.0 + ulp : 1.0 - ulp) : roughness;
            spread = std::max(spread, std::fabs(referenceGreen(N, V, L, metallic, r, s[0], s[1], s[2], s[3],
                                                               p.minRoughness, nullptr, fallback) -
                                                value));
        }
    }
    return spread + 32.0 * ulp * std::fabs(value) + p.flush;
}

// The Hammersley set's second coordinate: i's bits reversed, as a fraction.
double radicalInverse(uint32_t i) {
    uint32_t bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return bits * 2.3283064365386963e-10;
}

// The i-th of `samples` half vectors of numerics.comp's estimators: the Hammersley point mapped to
// the GGX distribution's pdf D N.H for alpha^2 = a2.
D3 ggxHalfVector(uint32_t i, uint32_t samples, double a2) {
    const double u1 = (i + 0.5) / samples, u2 = radicalInverse(i);
    const double cosH = std::sqrt((1.0 - u1) / ((1.0 - u1) + a2 * u1));
    const double sinH = std::sqrt(std::max(1.0 - cosH * cosH, 0.0)), phi = 2.0 * kPi * u2;
    return {sinH * std::cos(phi), sinH * std::sin(phi), cosH};
}

// The directional albedo estimator of numerics.comp (MODE 1), in double with the same samples.
double referenceAlbedo(double nv, double perceptual, uint32_t samples) {
    const double r = std::clamp(perceptual, 0.045, 1.0), a = r * r, a2 = a * a;
    const D3 V{std::sqrt(std::max(1.0 - nv * nv, 0.0)), 0.0, nv};
    const double k = (r + 1.0) * (r + 1.0) / 8.0;
    double sum = 0.0;
    for (uint32_t i = 0; i < samples; ++i) {
        const D3 H = ggxHalfVector(i, samples, a2);
        const double cosH = H.z;
        const double vh = dot(V, H);
        const D3 L = H * (2.0 * vh) + V * -1.0;
        if (L.z <= 0.0 || vh <= 0.0) continue;
        const double nvg = std::max(nv, 1e-4), nlg = std::max(L.z, 1e-4);
        const double G = nvg / (nvg * (1.0 - k) + k) * (nlg / (nlg * (1.0 - k) + k));
        // f * n.l / pdf with f = D G / (4 n.v n.l) and pdf = D n.h / (4 v.h): D cancels.
        sum += G * vh * L.z / (nvg * nlg * cosH);
    }
    return sum / samples;
}

// The weak white furnace's estimator of numerics.comp (MODE 1, GEOMETRY 1), in double with the same
// samples: G1(V) max(V.H, 0) / (N.V N.H) for half vectors drawn with pdf D N.H, G1 Smith's for GGX.
double referenceFurnace(double nv, double perceptual, uint32_t samples) {
    const double r = std::clamp(perceptual, 0.045, 1.0), a = r * r, a2 = a * a;
    const D3 V{std::sqrt(std::max(1.0 - nv * nv, 0.0)), 0.0, nv};
    const double g1 = 2.0 * nv / (nv + std::sqrt(a2 + (1.0 - a2) * nv * nv));
    double sum = 0.0;
    for (uint32_t i = 0; i < samples; ++i) {
        const D3 H = ggxHalfVector(i, samples, a2);
        const double cosH = H.z;
        sum += g1 * std::max(dot(V, H), 0.0) / (nv * cosH);
    }
    return sum / samples;
}

// The colour functions in double are tests/tools/tone_curves.hpp's.
// Their bounds, from the same precision rules: pow(x, y) is inherited from exp2(y log2 x), with
// exp2 within 3 + 2|x| ULP and log2 within 3 ULP outside [0.5, 2] and 2^-21 absolute inside. For
// the encode, y log2 x lies in [-3.5, 0]: 10 ULP from exp2 and 1.055 * 2^-21 / 2.4 from log2, so
// 2e-6 absolute with a factor 2 of margin. For the decode, y log2 x lies in [-10, 0]: 23 ULP and
// 2.4 * 2^-21 relative, so 5e-6 relative. The tone curves are a few correctly rounded operations
// and one division (2.5 ULP): 16 ULP relative. Values within 2 ULP of a branch threshold may take
// the other branch; both branches agree there to the same bounds. Hill's fit (functions 5 to 7):
// the input matrix has positive entries (3 ULP relative, and 2.5 for the division by 0.6), the
// curve's division 2.5 ULP more, about 8 ULP on each curve value below 1.02; the output matrix
// cancels (coefficients of magnitude up to 2.2 in a row): 2.2 x 1.02 x (8 + 3) ULP, so 32 ULP
// absolute with margin. (Its numerator v (v + a) - b cancels near its root, but only to an
// absolute error of 2 ULP of b = 9e-5.)
bool colourWithinBound(int function, double x, double gpu) {
    const double ulp = std::ldexp(1.0, -24);
    switch (function) {
    case 0: return std::fabs(gpu - vkt::test::srgbEncode(x)) <= 2e-6;
    case 1: return std::fabs(gpu - vkt::test::srgbDecode(x)) <= 5e-6 * vkt::test::srgbDecode(x) + 1e-9;
    case 2: return std::fabs(gpu - vkt::test::reinhard(x)) <= 16 * ulp * vkt::test::reinhard(x) + 1e-38;
    case 3: return std::fabs(gpu - vkt::test::acesFilmic(x)) <= 16 * ulp * vkt::test::acesFilmic(x) + 1e-38;
    case 5: return std::fabs(gpu - vkt::test::acesFitted({x, x, x})[1]) <= 32 * ulp;
    case 6: return std::fabs(gpu - vkt::test::acesFitted({x, 0.0, 0.0})[0]) <= 32 * ulp;
    default: return std::fabs(gpu - vkt::test::acesFitted({x, 0.0, 0.0})[1]) <= 32 * ulp;
    }
}

std::vector<Sample> colourInputs() {
    std::vector<float> values = {0.0f,       -0.0f, 1e-40f, -1e-40f, 1e-30f, 1e-8f, 0.0031308f, 0.04045f, 0.5f,   1.0f,
                                 1.0000001f, 2.0f,  11.0f,  64.0f,   1e4f,   1e30f, -1.0f,      -1e30f,   3.4e38f};
    for (int i = 0; i <= 4096; ++i) values.push_back(float(i) / 4096.0f);
    for (int e = -300; e <= 300; ++e) values.push_back(std::pow(10.0f, float(e) / 10.0f));
    std::vector<Sample> out;
    for (float v : values) out.push_back({{}, {}, {}, {v, 0, 0, 0}});
    return out;
}

// ---- the inputs: every edge the issue names, crossed ----
std::vector<Sample> hardInputs() {
    const float roughness[] = {0.0f, 0.045f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f};
    const float nDotV[] = {-1.0f, -1e-7f, 0.0f, 1e-7f, 1e-4f, 0.01f, 0.1f, 0.5f, 0.9f, 1.0f};
    const float nDotL[] = {-0.5f, 0.0f, 1e-7f, 1e-4f, 0.1f, 0.5f, 1.0f};
    const float azimuth[] = {0.0f, 1.5707964f, 3.1415927f};
    const float distance[] = {0.0f, 1e-8f, 1.0f, 1e3f};
    const float intensity[] = {1e-30f, 1.0f, 1e30f, 1e-40f /* a denormal */};
    std::vector<Sample> out;
    auto dir = [](float cosTheta, float phi) {
        const float s = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
        return std::array<float, 3>{s * std::cos(phi), s * std::sin(phi), cosTheta};
    };
    size_t counter = 0;
    for (float r : roughness)
        for (float nv : nDotV)
            for (float nl : nDotL)
                for (float phi : azimuth)
                    for (float metallic : {0.0f, 1.0f})
                        for (float d : distance) {
                            const auto v = dir(nv, 0.0f), l = dir(nl, phi);
                            out.push_back({{0, 0, 1, 0},
                                           {v[0], v[1], v[2], 0},
                                           {l[0], l[1], l[2], 0},
                                           {r, metallic, d, intensity[counter++ % 4]}});
                        }
    // The special geometries: N = V = L exactly (N.H = 1); L = -V; a zero normal; zero V and L;
    // V.H just above 1 by rounding; a normal of denormal length.
    for (float r : roughness)
        for (float metallic : {0.0f, 1.0f}) {
            out.push_back({{0, 0, 1, 0}, {0, 0, 1, 0}, {0, 0, 1, 0}, {r, metallic, 1, 1}});
            out.push_back({{0, 0, 1, 0}, {0.6f, 0, 0.8f, 0}, {-0.6f, 0, -0.8f, 0}, {r, metallic, 1, 1}});
            out.push_back({{0, 0, 0, 0}, {0, 0, 1, 0}, {0, 0.6f, 0.8f, 0}, {r, metallic, 1, 1}});
            out.push_back({{0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {r, metallic, 1, 1}});
            out.push_back({{0, 0, 1, 0}, {1e-3f, 0, 1.0000001f, 0}, {-1e-3f, 0, 1.0000001f, 0}, {r, metallic, 1, 1}});
            out.push_back({{0, 0, 1e-40f, 0}, {0, 0, 1, 0}, {0, 0.6f, 0.8f, 0}, {r, metallic, 1, 1}});
        }
    return out;
}

// Chapter 11: integrator x step x drag x position x velocity x softening x attractor strength.
std::vector<Sample> integratorInputs() {
    const float steps[] = {1e-40f /* a denormal */, 1e-8f, 1e-4f, 1.0f / 60.0f, 0.5f, 10.0f, 1e4f};
    const float drags[] = {0.0f, 1e-8f, 1e-3f, 0.1f, 1.0f, 10.0f, 1e6f};
    const float positions[][3] = {{0, 0, 0}, {1e-20f, 0, 0}, {1e-3f, 0, 0}, {1, 2, 3}, {1e6f, 0, 0}, {1e20f, 1e20f, 0}};
    const float velocities[][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1e10f, 0}};
    std::vector<Sample> out;
    for (int integrator = 0; integrator < 5; ++integrator)
        for (float h : steps)
            for (float k : drags)
                for (const auto& x : positions)
                    for (const auto& v : velocities)
                        for (float softening2 : {0.0f, 0.01f})
                            for (float strength : {0.0f, 1.0f})
                                out.push_back({{x[0], x[1], x[2], float(integrator)},
                                               {v[0], v[1], v[2], h},
                                               {strength, softening2, k, 0},
                                               {}});
    return out;
}

struct StepResult {
    glm::dvec3 x, v;
};
vkt::test::Physics physicsOf(const Sample& s) {
    vkt::test::Physics f;
    f.gravityOn = f.dragOn = true;
    f.attractorOn = s.l[0] != 0.0f; // a zero point mass is not compiled in (the plan leaves it out)
    f.gravity = {0.0, -9.81, 0.0};
    f.drag = s.l[2];
    f.strength = s.l[0];
    f.softening2 = s.l[1];
    return f;
}
StepResult referenceStep(const Sample& s, double dx, double dv, double dh) {
    const vkt::test::Physics f = physicsOf(s);
    glm::dvec3 x{s.n[0], s.n[1], s.n[2]}, v{s.v[0], s.v[1], s.v[2]};
    x *= 1.0 + dx;
    v *= 1.0 + dv;
    f.step(int(s.n[3]), double(s.v[3]) * (1.0 + dh), x, v);
    return {x, v};
}

// The bound on one step's GPU result, from the precision rules quoted at boundFor: the reference
// evaluated with x, v and h perturbed by 4 ULP (the rounding of the operations that feed each
// term), so that ill-conditioned states (close to the point mass) get the slack they need, plus
// 64 ULP of the terms' magnitudes for the step's own operations, and (3 + 2 k h) ULP of the
// velocity for exp(-k h), as the precision appendix allows for exp, and what flushing a denormal
// to zero may lose.
double integratorBound(const Sample& s, const StepResult& ref, int component, bool velocity) {
    const double ulp = std::ldexp(1.0, -24), delta = 4.0 * ulp;
    double spread = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const StepResult r = referenceStep(s, (corner & 1) ? delta : -delta, (corner & 2) ? delta : -delta,
                                           (corner & 4) ? delta : -delta);
        const double a = velocity ? r.v[component] : r.x[component], b = velocity ? ref.v[component] : ref.x[component];
        spread = std::max(spread, std::fabs(a - b));
    }
    const double h = s.v[3], x0 = glm::length(glm::dvec3(s.n[0], s.n[1], s.n[2]));
    const double v0 = glm::length(glm::dvec3(s.v[0], s.v[1], s.v[2]));
    const vkt::test::Physics f = physicsOf(s);
    const double a =
        std::max(glm::length(f.acceleration(glm::dvec3(s.n[0], s.n[1], s.n[2]))), glm::length(f.acceleration(ref.x)));
    const double scale = velocity ? v0 + a * h + glm::length(ref.v) : x0 + v0 * h + a * h * h + glm::length(ref.x);
    // Without shaderDenormPreserveFloat32 any denormal operand or result may be flushed to zero: an
    // absolute error of up to 2^-126 in an operand, times the magnitudes it is multiplied with.
    const double flush = std::ldexp(1.0, -126) * (1.0 + x0 + v0 + a + glm::length(ref.x) + glm::length(ref.v));
    return spread + (64.0 + 3.0 + 2.0 * double(s.l[2]) * h) * ulp * scale + flush;
}

// Where a non-finite step is what float arithmetic must give: at the unsoftened point mass's
// centre (0/0; the update turns it into a birth), or where the exact result leaves float's range.
bool singularOrOverflow(const Sample& s, const StepResult& ref) {
    const double eps2 = s.l[1];
    const double r2 = glm::dot(glm::dvec3(s.n[0], s.n[1], s.n[2]), glm::dvec3(s.n[0], s.n[1], s.n[2])) + eps2;
    const bool singular = r2 < 1e-36 || glm::dot(ref.x, ref.x) + eps2 < 1e-36; // float flushes or underflows
    const double big = 3.4e38;
    const bool overflow = !(std::fabs(ref.x.x) < big && std::fabs(ref.x.y) < big && std::fabs(ref.x.z) < big &&
                            std::fabs(ref.v.x) < big && std::fabs(ref.v.y) < big && std::fabs(ref.v.z) < big);
    return singular || overflow;
}

struct Run {
    std::vector<float> results; // 8 floats per sample
};

Run runHarness(const vkt::Device& device, const vkt::SpirvShader& code, int mode, const std::vector<Sample>& inputs,
               uint32_t geometry = 0) {
    const VkDevice dev = device.handle;
    const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    const vkt::Buffer in =
        vkt::createBuffer(device, inputs.size() * sizeof(Sample), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, host);
    const vkt::Buffer out = vkt::createBuffer(device, inputs.size() * 32, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, host);
    std::memcpy(in.mapped, inputs.data(), inputs.size() * sizeof(Sample));
    const std::vector<VkDescriptorSetLayoutBinding> bindings = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    const vkt::DescriptorSetLayout setLayout = vkt::createSetLayout(dev, bindings);
    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(uint32_t)};
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(dev, {setLayout}, {range});
    const vkt::DescriptorPool pool = vkt::createPoolFor(dev, bindings, 1);
    const VkDescriptorSet set = vkt::allocateSets(dev, pool, setLayout, 1).front();
    vkt::writeBufferDescriptor(dev, set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, in.handle);
    vkt::writeBufferDescriptor(dev, set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, out.handle);
    const vkt::ShaderModule module = vkt::createShaderModule(dev, code);
    vkt::Specialization constants;
    constants.set(0, mode);
    constants.set(2, geometry);
    const vkt::Pipeline pipeline = vkt::createComputePipeline(dev, module, layout, &constants);
    const uint32_t count = static_cast<uint32_t>(inputs.size());
    vkt::submitAndWait(device, [&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof count, &count);
        vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
        const VkMemoryBarrier2 toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                      .srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                      .srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                      .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                      .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
        const VkDependencyInfo dep{
            .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &toHost};
        vkCmdPipelineBarrier2(cmd, &dep);
    });
    Run run;
    run.results.resize(size_t(count) * 8);
    std::memcpy(run.results.data(), out.mapped, run.results.size() * sizeof(float));
    return run;
}

std::string roughnessClass(float r) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", static_cast<double>(r));
    return b;
}

void run(const vkt::Options& options) {
    const std::string dir = vkt::shaderDirectory(options);
    const vkt::SpirvShader code = vkt::loadSpirv(dir + "/numerics.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT);
    vkt::Instance instance = vkt::createInstance({.appName = kTool.name, .validation = options.validation});
    vkt::Device device = vkt::selectAndCreateDevice(
        instance.handle, VK_NULL_HANDLE,
        {.requiredFeatures = {vkt::Feature::Synchronization2}, .optionalFeatures = {vkt::Feature::ShaderFloat16}},
        options.device);
    std::printf("numerics on %s (%s %s)\n", device.info.name.c_str(), device.info.driverName.c_str(),
                device.info.driverInfo.c_str());
    // The float controls the device offers: whether a shader may ask for NaN and infinity to be
    // preserved, and what happens to denormals (docs/numerics.md, "Float controls").
    VkPhysicalDeviceVulkan12Properties v12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &v12};
    vkGetPhysicalDeviceProperties2(device.physical, &props);
    std::printf("float controls (fp32): SignedZeroInfNanPreserve %s, DenormPreserve %s, DenormFlushToZero %s\n",
                v12.shaderSignedZeroInfNanPreserveFloat32 ? "offered" : "not offered",
                v12.shaderDenormPreserveFloat32 ? "offered" : "not offered",
                v12.shaderDenormFlushToZeroFloat32 ? "offered" : "not offered");
    std::printf("fp16: shaderFloat16 %s; float controls: SignedZeroInfNanPreserve %s, DenormPreserve %s, "
                "DenormFlushToZero %s\n",
                device.has(vkt::Feature::ShaderFloat16) ? "offered" : "not offered",
                v12.shaderSignedZeroInfNanPreserveFloat16 ? "offered" : "not offered",
                v12.shaderDenormPreserveFloat16 ? "offered" : "not offered",
                v12.shaderDenormFlushToZeroFloat16 ? "offered" : "not offered");

    //> checks
    const std::vector<Sample> inputs = hardInputs();
    const Run grid = runHarness(device, code, 0, inputs);
    size_t oursNonFinite = 0, outOfBound = 0, guideNonFinite = 0;
    double worstRatio = 0.0;
    std::map<std::string, size_t> guideWhere; // "roughness r, N.V class" -> non-finite outputs
    for (size_t i = 0; i < inputs.size(); ++i) {
        const Sample& s = inputs[i];
        const float* ours = &grid.results[8 * i];
        const float* guide = ours + 4;
        for (int c = 0; c < 4; ++c) oursNonFinite += std::isfinite(ours[c]) ? 0 : 1;
        bool guideBad = false;
        for (int c = 0; c < 4; ++c) guideBad = guideBad || !std::isfinite(guide[c]);
        if (guideBad) {
            ++guideNonFinite;
            const float nv = s.v[2];
            const std::string where = "roughness " + roughnessClass(s.params[0]) +
                                      (nv <= 0.0f   ? ", N.V <= 0"
                                       : nv < 1e-3f ? ", N.V < 1e-3"
                                                    : ", N.V >= 1e-3") +
                                      (s.params[2] == 0.0f ? ", light at the surface" : "");
            ++guideWhere[where];
        }
        const D3 N{s.n[0], s.n[1], s.n[2]}, V{s.v[0], s.v[1], s.v[2]}, L{s.l[0], s.l[1], s.l[2]};
        const double ref = referenceGreen(N, V, L, s.params[1], s.params[0], 0, 0, 0, 0);
        const double bound = boundFor(N, V, L, s.params[1], s.params[0], ref);
        const double error = std::fabs(double(ours[1]) - ref);
        worstRatio = std::max(worstRatio, error / bound);
        if (error > bound) {
            if (outOfBound < 5)
                std::printf("  out of bound: sample %zu (r %g, N.V %g): GPU %.9g, reference %.9g, bound %.3g\n", i,
                            double(s.params[0]), double(s.v[2]), double(ours[1]), ref, bound);
            ++outOfBound;
        }
    }
    std::printf("%zu inputs: %zu non-finite outputs of ours, %zu outside the precision bound (worst: %.3g of the "
                "bound); the guide's functions: %zu inputs with NaN or Inf\n",
                inputs.size(), oursNonFinite, outOfBound, worstRatio, guideNonFinite);

    // The same functions in fp16, where the device has it: finite everywhere; within the fp16
    // bound wherever the exact lobe fits fp16's range; saturated, not infinite, where it does not.
    size_t halfNonFinite = 0, halfOutOfBound = 0, halfSaturated = 0, halfFloatFloorsNonFinite = 0;
    double halfWorstRatio = 0.0, halfWorstRelative = 0.0, halfMedianRelative = 0.0;
    std::vector<double> halfRelative;
    const bool half = device.has(vkt::Feature::ShaderFloat16);
    if (half) {
        const vkt::SpirvShader halfCode = vkt::loadSpirv(dir + "/numerics_half.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT);
        const Run halfGrid = runHarness(device, halfCode, 0, inputs);
        for (size_t i = 0; i < inputs.size(); ++i) {
            const Sample& s = inputs[i];
            const float* value = &halfGrid.results[8 * i + 4];
            bool finite = true;
            for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(value[c]);
            if (!finite) {
                ++halfNonFinite;
                continue;
            }
            const D3 N{s.n[0], s.n[1], s.n[2]}, V{s.v[0], s.v[1], s.v[2]}, L{s.l[0], s.l[1], s.l[2]};
            double lobe = 0.0;
            const double ref = referenceGreen(N, V, L, s.params[1], s.params[0], 0, 0, 0, 0, kHalf.minRoughness, &lobe);
            const double bound = boundFor(N, V, L, s.params[1], s.params[0], ref, kHalf);
            const double error = std::fabs(double(value[1]) - ref);
            if (lobe > 65504.0) { // the exact value has no fp16: it may only be cut to the largest
                ++halfSaturated;
                if (double(value[1]) > ref + bound) ++halfOutOfBound;
                continue;
            }
            halfWorstRatio = std::max(halfWorstRatio, error / bound);
            const D3 n = normalized(N, {0, 0, 1}), sum = normalized(V, n) + normalized(L, n);
            // A sharp highlight moves with fp16's rounding of the half vector (the bound allows it);
            // the typical error is measured where the lobe is wide: roughness >= 0.25.
            if (ref > 1e-2 && dot(sum, sum) > 1e-2 && s.params[0] >= 0.25f) {
                halfWorstRelative = std::max(halfWorstRelative, error / ref);
                halfRelative.push_back(error / ref);
            }
            if (error > bound) {
                if (halfOutOfBound < 5)
                    std::printf(
                        "  fp16 out of bound: sample %zu (r %g, N.V %g): GPU %.6g, reference %.6g, bound %.3g\n", i,
                        double(s.params[0]), double(s.v[2]), double(value[1]), ref, bound);
                ++halfOutOfBound;
            }
        }
        if (!halfRelative.empty()) {
            std::nth_element(halfRelative.begin(), halfRelative.begin() + halfRelative.size() / 2, halfRelative.end());
            halfMedianRelative = halfRelative[halfRelative.size() / 2];
        }
        // The same in fp16 with float's floors (roughness 0.045, no saturation): what fp16's own prevent.
        const Run floatFloors = runHarness(
            device, vkt::loadSpirv(dir + "/numerics_half_float_floors.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT), 0,
            inputs);
        for (size_t i = 0; i < inputs.size(); ++i)
            for (int c = 0; c < 3; ++c)
                if (!std::isfinite(floatFloors.results[8 * i + 4 + c])) {
                    ++halfFloatFloorsNonFinite;
                    break;
                }
        std::printf("fp16: %zu inputs: %zu non-finite outputs, %zu outside the fp16 bound (worst: %.3g of the bound; "
                    "relative error at roughness >= 0.25 where the value exceeds 0.01: median %.3g, worst %.3g), %zu "
                    "saturated where "
                    "the exact lobe exceeds 65504; with float's floors instead of fp16's: %zu inputs with NaN or Inf\n",
                    inputs.size(), halfNonFinite, halfOutOfBound, halfWorstRatio, halfMedianRelative, halfWorstRelative,
                    halfSaturated, halfFloatFloorsNonFinite);
    } else {
        std::printf("fp16: not offered by this device; the fp16 checks did not run\n");
    }

    // The colour functions over any float: finite, in [0, 1], and within their bounds.
    const std::vector<Sample> values = colourInputs();
    const Run colour = runHarness(device, code, 2, values);
    size_t colourNonFinite = 0, colourOutOfBound = 0;
    double guideDecodeWorst = 0.0;
    for (size_t i = 0; i < values.size(); ++i) {
        const double x = values[i].params[0];
        for (int f : {0, 1, 2, 3, 5, 6, 7}) { // 4 is the guide's decode
            const float y = colour.results[8 * i + size_t(f)];
            if (!std::isfinite(y) || y < 0.0f || y > 1.0f)
                ++colourNonFinite;
            else if (!colourWithinBound(f, x, y)) {
                if (colourOutOfBound < 5)
                    std::printf("  colour function %d out of bound at %.9g: %.9g\n", f, x, double(y));
                ++colourOutOfBound;
            }
        }
        if (x >= 0.0 && x <= 1.0)
            guideDecodeWorst =
                std::max(guideDecodeWorst, std::fabs(double(colour.results[8 * i + 4]) - vkt::test::srgbDecode(x)));
    }
    std::printf("colour functions over %zu values: %zu outputs non-finite or outside [0, 1], %zu outside the bound; "
                "decoding with pow(x, 2.2) is off by up to %.4f\n",
                values.size(), colourNonFinite, colourOutOfBound, guideDecodeWorst);
    if (colourNonFinite > 0 || colourOutOfBound > 0)
        throw vkt::Error("the colour functions failed on " + std::to_string(colourNonFinite + colourOutOfBound) +
                         " values");

    // Chapter 11's integrators: one step from each hard state.
    const std::vector<Sample> states = integratorInputs();
    const Run steps = runHarness(device, code, 3, states);
    size_t stepNonFinite = 0, stepExpected = 0, stepOutOfBound = 0, naiveWrong = 0;
    double stepWorst = 0.0, decayWorst = 0.0, naiveWorst = 0.0;
    for (size_t i = 0; i < states.size(); ++i) {
        const Sample& s = states[i];
        const float* x = &steps.results[8 * i];
        const float* v = x + 4;
        const StepResult ref = referenceStep(s, 0, 0, 0);
        const bool finite = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]) && std::isfinite(v[0]) &&
                            std::isfinite(v[1]) && std::isfinite(v[2]);
        if (singularOrOverflow(s, ref)) {
            stepExpected += finite ? 0 : 1;
        } else if (!finite) {
            if (stepNonFinite < 5)
                std::printf("  integrator %d non-finite: x (%g %g %g) v (%g %g %g) h %g k %g GM %g eps2 %g\n",
                            int(s.n[3]), double(s.n[0]), double(s.n[1]), double(s.n[2]), double(s.v[0]), double(s.v[1]),
                            double(s.v[2]), double(s.v[3]), double(s.l[2]), double(s.l[0]), double(s.l[1]));
            ++stepNonFinite;
        } else {
            for (int c = 0; c < 3; ++c)
                for (const bool vel : {false, true}) {
                    const double gpu = vel ? v[c] : x[c], want = vel ? ref.v[c] : ref.x[c];
                    const double bound = integratorBound(s, ref, c, vel), error = std::fabs(gpu - want);
                    stepWorst = std::max(stepWorst, error / bound);
                    if (error > bound) {
                        if (stepOutOfBound < 5)
                            std::printf("  integrator %d out of bound (%s[%d]): GPU %.9g, reference %.9g, bound %.3g; "
                                        "x (%g %g %g) v (%g %g %g) h %g k %g GM %g\n",
                                        int(s.n[3]), vel ? "v" : "x", c, gpu, want, bound, double(s.n[0]),
                                        double(s.n[1]), double(s.n[2]), double(s.v[0]), double(s.v[1]), double(s.v[2]),
                                        double(s.v[3]), double(s.l[2]), double(s.l[0]));
                        ++stepOutOfBound;
                    }
                }
        }
        // The closed form's (1 - e^(-u)) / k, u = k h: guarded, and naive, against double's expm1.
        const double k = s.l[2], h = s.v[3], u = k * h;
        if (k > 0 && u >= 1e-12 && u <= 1e6 && s.n[3] == 0.0f) {
            const double want = -std::expm1(-u) / k;
            decayWorst = std::max(decayWorst, std::fabs(double(x[3]) - want) / want);
            const double naive = std::fabs(double(v[3]) - want) / want;
            naiveWorst = std::max(naiveWorst, naive);
            naiveWrong += naive > 1e-3 ? 1 : 0;
        }
    }
    std::printf("integrators over %zu states: %zu non-finite steps where float can be finite, %zu at the point mass's "
                "centre or overflowing (as float must), %zu outside the bound (worst: %.3g of the bound); "
                "(1 - e^(-kh)) / k guarded within %.3g relative, naive off by up to %.3g (%zu states over 1e-3)\n",
                states.size(), stepNonFinite, stepExpected, stepOutOfBound, stepWorst, decayWorst, naiveWorst,
                naiveWrong);
    if (stepNonFinite > 0 || stepOutOfBound > 0)
        throw vkt::Error("the integrators failed on " + std::to_string(stepNonFinite + stepOutOfBound) + " states");
    if (decayWorst > 1e-5) throw vkt::Error("the guarded (1 - e^(-kh)) / k is off by " + std::to_string(decayWorst));

    // The directional albedo of the specular lobe, F = 1, on a 32x32 grid of (N.V, roughness).
    std::vector<Sample> cells;
    for (int a = 0; a < 32; ++a)
        for (int b = 0; b < 32; ++b)
            cells.push_back({{}, {}, {}, {(float(a) + 0.5f) / 32.0f, (float(b) + 0.5f) / 32.0f, 0, 0}});
    const Run albedo = runHarness(device, code, 1, cells);
    double maxAlbedo = 0.0, worstAlbedoError = 0.0;
    size_t worstCell = 0;
    std::string csv = "n_dot_v,roughness,albedo\n";
    for (size_t c = 0; c < cells.size(); ++c) {
        const double e = albedo.results[8 * c];
        const double ref = referenceAlbedo(cells[c].params[0], cells[c].params[1], 4096);
        maxAlbedo = std::max(maxAlbedo, e);
        const double relative = std::fabs(e - ref) / std::max(ref, 1e-6);
        if (relative > worstAlbedoError) {
            worstAlbedoError = relative;
            worstCell = c;
        }
        char row[96];
        std::snprintf(row, sizeof row, "%.6f,%.6f,%.6f\n", double(cells[c].params[0]), double(cells[c].params[1]), e);
        csv += row;
    }
    std::printf("directional albedo (specular, F = 1): max %.6f over 32x32 cells; worst relative difference from "
                "the double integration %.3g (N.V %.4f, roughness %.4f)\n",
                maxAlbedo, worstAlbedoError, double(cells[worstCell].params[0]), double(cells[worstCell].params[1]));
    // The weak white furnace (Heitz 2014) with Smith's own G1 for GGX (the --geometry smith-ggx
    // variant): the GGX distribution's visible normals integrate to exactly 1 for every N.V and
    // roughness, an identity of the published theory. The GPU's estimate must equal the same
    // estimator in double to rounding, and that estimator must converge to 1: with 64 times the
    // samples, within 2e-3 on the grazing row (N.V = 1/64, the hardest) and a middle one. And with
    // Smith's G, where published single-scatter tables and this lobe meet: the albedo tends to 1
    // as the roughness falls, at every N.V.
    const Run smith = runHarness(device, code, 1, cells, 1);
    double furnaceGpu = 0.0, furnaceConverged = 0.0, smithSmoothLowest = 1.0;
    for (size_t c = 0; c < cells.size(); ++c) {
        const double nv = cells[c].params[0], r = cells[c].params[1];
        furnaceGpu = std::max(furnaceGpu, std::fabs(double(smith.results[8 * c + 1]) - referenceFurnace(nv, r, 4096)));
        if (c / 32 == 0 || c / 32 == 16)
            furnaceConverged = std::max(furnaceConverged, std::fabs(referenceFurnace(nv, r, 4096 * 64) - 1.0));
        if (r < 1.0 / 32.0) // the smoothest column, clamped to the roughness floor
            smithSmoothLowest = std::min(smithSmoothLowest, double(smith.results[8 * c]));
    }
    std::printf("weak white furnace (Smith G1 of GGX): the GPU within %.3g of the double estimator; with 64x the "
                "samples that estimator is within %.3g of 1; the Smith albedo on the roughness floor is at least %.4f "
                "at every N.V (Schlick-GGX: %.4f at the lowest N.V)\n",
                furnaceGpu, furnaceConverged, smithSmoothLowest, double(albedo.results[0]));
    //< checks

    if (options.has("--albedo")) vkt::writeFileAtomically(options.value("--albedo", ""), csv);
    if (options.has("--report")) {
        std::string md = "| where | inputs with NaN or Inf (guide's functions) |\n| --- | --- |\n";
        for (const auto& [where, n] : guideWhere) md += "| " + where + " | " + std::to_string(n) + " |\n";
        md += "\n" + std::to_string(inputs.size()) + " inputs; ours: " + std::to_string(oursNonFinite) +
              " non-finite outputs, " + std::to_string(outOfBound) +
              " outside the bound; guide: " + std::to_string(guideNonFinite) + " inputs with a non-finite output.\n";
        if (half)
            md += "\nfp16: " + std::to_string(inputs.size()) + " inputs; " + std::to_string(halfNonFinite) +
                  " non-finite outputs, " + std::to_string(halfOutOfBound) + " outside the fp16 bound, " +
                  std::to_string(halfSaturated) + " saturated at 65504; relative error median " +
                  std::to_string(halfMedianRelative) + ", worst " + std::to_string(halfWorstRelative) +
                  " at roughness >= 0.25 where the value exceeds 0.01; with float's floors: " +
                  std::to_string(halfFloatFloorsNonFinite) + " inputs with NaN or Inf.\n";
        md += "\nIntegrators: " + std::to_string(states.size()) + " states, " + std::to_string(stepNonFinite) +
              " non-finite where float can be finite, " + std::to_string(stepExpected) +
              " non-finite at the point mass's centre or overflowing, " + std::to_string(stepOutOfBound) +
              " outside the bound; (1 - e^(-kh)) / k: guarded within " + std::to_string(decayWorst) +
              " relative, the naive formula off by more than 1e-3 in " + std::to_string(naiveWrong) + " states.\n";
        vkt::writeFileAtomically(options.value("--report", ""), md);
    }
    if (oursNonFinite > 0)
        throw vkt::Error(std::to_string(oursNonFinite) + " non-finite outputs of the shading functions");
    if (outOfBound > 0) throw vkt::Error(std::to_string(outOfBound) + " GPU values outside the precision bound");
    if (halfNonFinite > 0)
        throw vkt::Error(std::to_string(halfNonFinite) + " non-finite outputs of the shading functions in fp16");
    if (halfOutOfBound > 0)
        throw vkt::Error(std::to_string(halfOutOfBound) + " fp16 values outside the fp16 precision bound");
    if (half && halfFloatFloorsNonFinite == 0)
        throw vkt::Error("fp16 with float's floors gave no NaN or Inf: the fp16 floors are not being tested");
    if (maxAlbedo > 1.0 + 1e-3) throw vkt::Error("the specular albedo exceeds 1: " + std::to_string(maxAlbedo));
    if (worstAlbedoError > 1e-3)
        throw vkt::Error("the GPU's albedo differs from the double integration by " + std::to_string(worstAlbedoError));
    if (guideNonFinite == 0)
        throw vkt::Error("the guide's unguarded functions gave no NaN: the harness is not testing them");
    if (furnaceGpu > 1e-4 || furnaceConverged > 2e-3)
        throw vkt::Error("the weak white furnace: the GPU is off the double estimator by " +
                         std::to_string(furnaceGpu) + ", which is off 1 by " + std::to_string(furnaceConverged));
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kTool, run);
}
