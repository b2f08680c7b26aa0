// Tests: the directional albedo of the GGX specular lobe with F = 1, the integral over the
// hemisphere of (D G / (4 N.V N.L)) N.L for a view at N.V, in double, estimated with half vectors
// drawn from the GGX distribution (Hammersley points), for the numerics harness and the white
// furnace of tests/pbr/reference. The geometry term is Schlick's GGX approximation with the k of
// analytic lights ((r + 1)^2 / 8) or of image-based light (r^2 / 2), or Smith's separable G1 of GGX.
#pragma once

#include "../numerics/shading_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace vkt::test {

enum class Geometry { SchlickAnalytic, SchlickImageBased, Smith };

// The Hammersley set's second coordinate: i's bits reversed, as a fraction.
inline double radicalInverse(uint32_t i) {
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
inline D3 ggxHalfVector(uint32_t i, uint32_t samples, double a2) {
    const double u1 = (i + 0.5) / samples, u2 = radicalInverse(i);
    const double cosH = std::sqrt((1.0 - u1) / ((1.0 - u1) + a2 * u1));
    const double sinH = std::sqrt(std::max(1.0 - cosH * cosH, 0.0)), phi = 2.0 * kPi * u2;
    return {sinH * std::cos(phi), sinH * std::sin(phi), cosH};
}

// The estimate with `samples` half vectors; r is clamped to the shading's floor 0.045, N.V and
// N.L to 1e-4 in the geometry term, as chapter 10 does.
inline double directionalAlbedo(double nv, double perceptual, uint32_t samples, Geometry geometry) {
    const double r = std::clamp(perceptual, 0.045, 1.0), a = r * r, a2 = a * a;
    const D3 V{std::sqrt(std::max(1.0 - nv * nv, 0.0)), 0.0, nv};
    const double k = geometry == Geometry::SchlickImageBased ? a / 2.0 : (r + 1.0) * (r + 1.0) / 8.0;
    auto g1 = [&](double x) {
        return geometry == Geometry::Smith ? 2.0 * x / (x + std::sqrt(a2 + (1.0 - a2) * x * x))
                                           : x / (x * (1.0 - k) + k);
    };
    double sum = 0.0;
    for (uint32_t i = 0; i < samples; ++i) {
        const D3 H = ggxHalfVector(i, samples, a2);
        const double cosH = H.z;
        const double vh = dot(V, H);
        const D3 L = H * (2.0 * vh) + V * -1.0;
        if (L.z <= 0.0 || vh <= 0.0) continue;
        const double nvg = std::max(nv, 1e-4), nlg = std::max(L.z, 1e-4);
        // f * n.l / pdf with f = D G / (4 n.v n.l) and pdf = D n.h / (4 v.h): D cancels.
        sum += g1(nvg) * g1(nlg) * vh * L.z / (nvg * nlg * cosH);
    }
    return sum / samples;
}

} // namespace vkt::test
