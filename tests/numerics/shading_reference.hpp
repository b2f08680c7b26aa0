// Tests: chapter 10's shading function in double precision, written from the formulas and the
// contract that shaders/include/brdf_functions.glsl states (not from its code), and the bound a
// GPU value may differ from it by under the Vulkan precision rules. tests/numerics runs both.
#pragma once

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>

namespace vkt::test {

struct D3 {
    double x, y, z;
};
inline D3 operator+(D3 a, D3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline D3 operator*(D3 a, double s) {
    return {a.x * s, a.y * s, a.z * s};
}
inline double dot(D3 a, D3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double length(D3 v) {
    const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (m == 0.0) return 0.0;
    const D3 u = v * (1.0 / m);
    return m * std::sqrt(dot(u, u));
}
inline bool finite(D3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

constexpr double kPi = 3.14159265358979323846;

// The contract's normalization: the fallback for a vector with a NaN or infinite component or
// whose largest component is below `minNormal` (the smallest normal number of the precision).
inline D3 contractNormalize(D3 v, D3 fallback, double minNormal) {
    if (!finite(v)) return fallback;
    const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(m >= minNormal)) return fallback;
    return v * (1.0 / length(v));
}

// One evaluation's inputs, after the contract: unit vectors, the base colour and metallic in
// [0, 1]; `black` when an input was NaN or infinite (the contract's result is then 0).
struct Shading {
    D3 n{}, v{}, l{};
    std::array<double, 3> base{};
    double metallic = 0.0, roughness = 0.0;
    bool black = false;
};

// The inputs as the shader receives them: N, V, the unit light direction L (formed in float from
// the light vector, as pbr.frag does), the base colour, metallic and perceptual roughness.
inline Shading shadingOf(D3 N, D3 V, D3 L, std::array<double, 3> base, double metallic, double roughness,
                         double minNormal) {
    Shading s;
    s.black = !finite(N) || !finite(V) || !finite(L) || !std::isfinite(base[0]) || !std::isfinite(base[1]) ||
              !std::isfinite(base[2]) || !std::isfinite(metallic) || !std::isfinite(roughness);
    if (s.black) return s;
    s.n = contractNormalize(N, {0, 0, 1}, minNormal);
    s.v = contractNormalize(V, s.n, minNormal);
    s.l = contractNormalize(L, s.n, minNormal);
    for (int c = 0; c < 3; ++c) s.base[c] = std::clamp(base[c], 0.0, 1.0);
    s.metallic = std::clamp(metallic, 0.0, 1.0);
    s.roughness = roughness;
    return s;
}

// The reflected radiance per unit incoming radiance, (diffuse + specular) N.L, per channel:
//   D = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2), a = r^2 (Trowbridge-Reitz, "GGX");
//   G = G1(n.v) G1(n.l), G1(x) = x / (x (1 - k) + k), k = (r + 1)^2 / 8 (Schlick-GGX, analytic lights);
//   F = F0 + (1 - F0)(1 - v.h)^5, F0 = 0.04 (1 - metallic) + base metallic (Schlick);
//   specular = F D G / (4 n.v n.l), diffuse = (1 - F)(1 - metallic) base / pi (Lambert).
// With the guards the contract documents: r >= minRoughness (0.045 in float, 0.089 in fp16), n.v
// and n.l >= 1e-4 inside the lobe, and H = N where V + L is zero. The cosines can be moved by dNV,
// dNL, dNH, dVH, and F0 by dF0 times (0.04 + base) (for the bound). `lobe`, where given, receives
// D G / (4 n.v n.l).
inline std::array<double, 3> referenceRgb(const Shading& s, double dNV = 0, double dNL = 0, double dNH = 0,
                                          double dVH = 0, double minRoughness = 0.045, double roughnessScale = 1.0,
                                          double* lobe = nullptr, double dF0 = 0.0) {
    if (lobe) *lobe = 0.0;
    if (s.black) return {0, 0, 0};
    const D3 sum = s.v + s.l;
    const D3 h = dot(sum, sum) > 0.0 ? sum * (1.0 / length(sum)) : s.n;
    const double nl = std::clamp(dot(s.n, s.l) + dNL, 0.0, 1.0);
    if (nl == 0.0) return {0, 0, 0};
    const double nv = std::clamp(dot(s.n, s.v) + dNV, 1e-4, 1.0);
    const double nh = std::clamp(dot(s.n, h) + dNH, 0.0, 1.0);
    const double vh = std::clamp(dot(s.v, h) + dVH, 0.0, 1.0);
    const double r = std::clamp(s.roughness * roughnessScale, minRoughness, 1.0), a = r * r, a2 = a * a;
    const double d = nh * nh * (a2 - 1.0) + 1.0;
    const double D = a2 / (kPi * d * d);
    const double k = (r + 1.0) * (r + 1.0) / 8.0;
    const double nlg = std::max(nl, 1e-4);
    const double G = nv / (nv * (1.0 - k) + k) * (nlg / (nlg * (1.0 - k) + k));
    const double lobeValue = D * G / (4.0 * nv * nlg);
    if (lobe) *lobe = lobeValue;
    const double schlick = std::pow(1.0 - vh, 5.0);
    std::array<double, 3> out{};
    for (int c = 0; c < 3; ++c) {
        const double F0 = 0.04 * (1.0 - s.metallic) + s.base[c] * s.metallic + dF0 * (0.04 + s.base[c]);
        const double F = F0 + (1.0 - F0) * schlick;
        out[c] = (F * lobeValue + (1.0 - F) * (1.0 - s.metallic) * s.base[c] / kPi) * nl;
    }
    return out;
}

// The bound a GPU value may differ from the reference by: an estimate from the Vulkan
// specification's precision appendix, not a proof. It allows, for fp32: +, -, * correctly rounded
// (either neighbour, unless RoundingModeRTE is declared); 1/x and x/y 2.5 ULP (for |y| in
// [2^-126, 2^126]); inversesqrt 2 ULP; clamp, min, max, frexp and ldexp exact; and it lets a
// compiler reassociate unless NoContraction is declared, so no count of operations binds. The
// budgets below follow those rules with margin, and the harness reports how much of them a device
// uses. A dot product of unit vectors (3 products, 2 sums) is
// then within 3 * 2^-24 of its exact value, and each normalization (inversesqrt and 3 products)
// adds about 3 ULP to a vector; L is normalized twice (pbr.frag, then cookTorrance). So each
// cosine the shader uses may be off by about 12 * 2^-24 absolute. A cosine with the half vector
// H = (V + L) / |V + L| is worse where V + L is short: the sum's absolute error (2 * 12 ULP) turns
// H by up to that over |V + L|, so those cosines may be off by 12 ULP * max(1, 2 / |V + L|), all
// of [-1, 1] where V + L vanishes (which covers H = N there). The bound propagates these through
// the formula by evaluating the reference at every corner of the intervals, and adds 32 ULP of
// the result for the roughly 20 correctly rounded operations and 3 divisions that follow. One
// operation cancels: F0 = mix(0.04, base, metallic), inherited from 0.04 (1 - m) + base m, is
// within about 3 ULP of (0.04 + base) absolute, which for a dark metal is many ULP of F0 itself;
// the bound adds what moving F0 by 4 ULP of (0.04 + base) changes.
//
// fp16 has the same rules in units of its own ULP (2^-11), and more: the inputs are rounded to
// fp16 first (2^-11 relative in each component: about 3 ULP more in each cosine, 2^-11 in the
// roughness and 2^-12 in the base colour and metallic, which the 32 ULP cover), and values below
// 2^-14 may be flushed to zero. So there each cosine may be off by 15 * 2^-11, the roughness by
// 2^-11 relative, and the result by 32 ULP plus 2^-14 absolute.
struct Precision {
    int bits;            // significand bits: 24 (float), 11 (fp16)
    double minNormal;    // safeNormalize's threshold on a vector's largest component
    double cosine;       // the cosines' error, in ULP
    bool roughness;      // the roughness input is rounded too
    double flush;        // values below this may be flushed to zero
    double minRoughness; // the roughness floor of that precision
};
constexpr Precision kFloat{24, FLT_MIN, 12.0, false, 1e-37, 0.045};
constexpr Precision kHalf{11, 6.103515625e-5, 15.0, true, 6.2e-5, 0.089};

inline std::array<double, 3> boundRgb(const Shading& s, const std::array<double, 3>& value, const Precision& p) {
    std::array<double, 3> bound{};
    if (s.black) return bound; // the contract's 0 is exact
    const double ulp = std::ldexp(1.0, -p.bits), delta = p.cosine * ulp;
    const double sumLength = length(s.v + s.l);
    const double deltaH = sumLength > 0.0 ? std::min(2.0, delta * std::max(1.0, 2.0 / sumLength)) : 2.0;
    std::array<double, 3> spread{};
    for (int corner = 0; corner < (p.roughness ? 32 : 16); ++corner) {
        const double scale = p.roughness ? ((corner & 16) ? 1.0 + ulp : 1.0 - ulp) : 1.0;
        const std::array<double, 3> r =
            referenceRgb(s, (corner & 1) ? delta : -delta, (corner & 2) ? delta : -delta,
                         (corner & 4) ? deltaH : -deltaH, (corner & 8) ? deltaH : -deltaH, p.minRoughness, scale);
        for (int c = 0; c < 3; ++c) spread[c] = std::max(spread[c], std::fabs(r[c] - value[c]));
    }
    for (const double dF0 : {-4.0 * ulp, 4.0 * ulp}) {
        const std::array<double, 3> r = referenceRgb(s, 0, 0, 0, 0, p.minRoughness, 1.0, nullptr, dF0);
        for (int c = 0; c < 3; ++c) spread[c] += std::fabs(r[c] - value[c]) / 2.0;
    }
    for (int c = 0; c < 3; ++c) bound[c] = spread[c] + 32.0 * ulp * std::fabs(value[c]) + p.flush;
    return bound;
}

// The falloff of a point light of intensity I at the light vector's length d, as the contract
// states it: I / max(d, 0.01)^2, and 0 for a light vector with a NaN or infinite component.
inline double referenceFalloff(D3 toLight, double intensity) {
    if (!finite(toLight)) return 0.0;
    const double d = std::max(length(toLight), 0.01);
    return intensity / (d * d);
}

} // namespace vkt::test
