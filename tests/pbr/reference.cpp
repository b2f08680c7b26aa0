// The double-precision reference of chapter 10's shading, written from the formulas (Cook-Torrance
// with GGX, Smith-Schlick-GGX with k = (r+1)^2/8, Fresnel-Schlick, Lambert weighted by
// (1 - F)(1 - metallic); inverse-square lights; the ambient term), and a comparison with the GPU.
//
//   pbr_reference SCENE.json IMAGE.pfm [--min-samples N] [--tolerance REL]
//   pbr_reference SCENE.json IMAGE.pfm --furnace LIMIT
//   pbr_reference --finite IMAGE.pfm MAX_LUMINANCE
//   pbr_reference --compare A.pfm B.pfm REL [FLOOR]
//
// --compare: the two images have the same size and every channel agrees within REL relative
// (to the larger magnitude, with 1e-6 as the floor) plus FLOOR (default 0) times the value that a
// tenth of the two images' non-zero channels exceed, an absolute term for values that are the
// small remainder of a cancellation: specialized pipelines against --uber (tests/pbr/uber_equal.sh
// derives both).
//
// --finite: every channel of every pixel is a finite number, none negative, and the largest
// luminance (Rec. 709 weights) is at most MAX_LUMINANCE.
//
// --furnace: the white furnace. Every pixel must be finite and no brighter than LIMIT (the
// environment's radiance) plus 1e-3 relative; per object, the mean, minimum and maximum are printed.
//
// For a grid of pixels and for the centre and three rings of every built-in sphere, the camera ray
// through the pixel centre is intersected (in double) with every triangle of the scene as the GPU
// draws it, and the hit's interpolated normal, UV and tangent shade it. A sample is skipped, and
// counted, where the GPU cannot be expected to agree to the tolerance: at an object's edge (the
// neighbouring pixels hit something else), where a texture is not uniform around the texel, and
// where the result is ill-conditioned (turning the normal by 1e-6 rad, more than fp32 rounding
// does, moves it by more than a tenth of the tolerance, or shifting the surface by half a step of
// the rasterizer's sub-pixel grid, 2^-9 pixel by default, moves it by more than half).
#include "../tools/ggx_albedo.hpp"
#include "../tools/pfm.hpp"
#include "error.hpp"
#include "scene.hpp"
#include "trace.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;
using vkt::test::Hit;
using vkt::test::srgbDecode;
using vkt::test::Tracer;
using vkt::test::uniformTexel;
constexpr double kPi = 3.14159265358979323846;

struct Pfm {
    int width = 0, height = 0;
    std::vector<float> rgb; // rows top to bottom
    dvec3 at(int x, int y) const {
        const float* p = &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3];
        return {p[0], p[1], p[2]};
    }
};

Pfm readPfm(const std::string& path) {
    vkt::FloatImage f = vkt::test::readPfm(path);
    return {int(f.width), int(f.height), std::move(f.rgb)};
}

//> reference-brdf
// Each term as the literature writes it, in double.
double ggxD(double nh, double alpha) {
    const double a2 = alpha * alpha, d = nh * nh * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}
double smithG(double nv, double nl, double r) {
    const double k = (r + 1.0) * (r + 1.0) / 8.0;
    return nv / (nv * (1.0 - k) + k) * (nl / (nl * (1.0 - k) + k));
}
dvec3 schlick(dvec3 f0, double vh) {
    return f0 + (1.0 - f0) * std::pow(1.0 - vh, 5.0);
}

struct Surface {
    dvec3 position, normal, base;
    double metallic, roughness, occlusion;
    dvec3 emissive;
};

// The outgoing radiance towards `eye`.
dvec3 shade(const vkt::Scene& scene, const Surface& s, const dvec3& eye) {
    const dvec3 n = glm::normalize(s.normal), v = glm::normalize(eye - s.position);
    const double nv = std::clamp(glm::dot(n, v), 1e-4, 1.0); // the model's grazing-view floor
    const double r = std::clamp(s.roughness, 0.045, 1.0);    // and its roughness floor
    const dvec3 f0 = glm::mix(dvec3(0.04), s.base, s.metallic);
    dvec3 out = s.emissive + dvec3(scene.ambient) * s.base * s.occlusion;
    for (const vkt::Light& light : scene.lights) {
        dvec3 l, radiance = dvec3(light.colour) * double(light.intensity);
        if (light.type == vkt::LightType::Directional) {
            l = -dvec3(light.direction);
        } else {
            const dvec3 d = dvec3(light.position) - s.position;
            const double dist = std::max(glm::length(d), 0.01);
            l = glm::normalize(d);
            radiance /= dist * dist;
            if (light.type == vkt::LightType::Spot) {
                const double co = std::cos(double(light.outerAngle)), ci = std::cos(double(light.innerAngle));
                const double t = std::clamp((glm::dot(-l, dvec3(light.direction)) - co) / (ci - co), 0.0, 1.0);
                radiance *= t * t;
            }
        }
        const double nl = glm::dot(n, l);
        if (nl <= 0.0) continue;
        const dvec3 h = glm::normalize(v + l);
        const dvec3 f = schlick(f0, std::clamp(glm::dot(v, h), 0.0, 1.0));
        const dvec3 specular = f * ggxD(std::clamp(glm::dot(n, h), 0.0, 1.0), r * r) *
                               smithG(nv, std::max(nl, 1e-4), r) / (4.0 * nv * std::max(nl, 1e-4));
        const dvec3 diffuse = (1.0 - f) * (1.0 - s.metallic) * s.base / kPi;
        out += (diffuse + specular) * radiance * nl;
    }
    return out;
}
//< reference-brdf

} // namespace

int main(int argc, char** argv) try {
    if (argc < 3) {
        std::fprintf(stderr, "usage: pbr_reference SCENE.json IMAGE.pfm [--min-samples N] [--tolerance REL]\n");
        return 2;
    }
    if (std::strcmp(argv[1], "--compare") == 0 && (argc == 5 || argc == 6)) {
        const Pfm a = readPfm(argv[2]), b = readPfm(argv[3]);
        const double rel = std::stod(argv[4]), floorFraction = argc == 6 ? std::stod(argv[5]) : 0.0;
        if (a.width != b.width || a.height != b.height) throw vkt::Error("the images differ in size");
        std::vector<double> magnitudes;
        for (const std::vector<float>* image : {&a.rgb, &b.rgb})
            for (const float v : *image)
                if (std::isfinite(v) && v != 0.0f) magnitudes.push_back(std::abs(double(v)));
        double brightest = 0; // the value a tenth of the non-zero channels exceed
        if (!magnitudes.empty()) {
            const auto at = magnitudes.begin() + std::ptrdiff_t(magnitudes.size() * 9 / 10);
            std::nth_element(magnitudes.begin(), at, magnitudes.end());
            brightest = *at;
        }
        const double absolute = floorFraction * brightest;
        double worst = 0;
        size_t outside = 0;
        for (size_t i = 0; i < a.rgb.size(); ++i) {
            const double x = a.rgb[i], y = b.rgb[i], larger = std::max({std::abs(x), std::abs(y), 1e-6});
            // The error in units of the allowance: at most 1 passes.
            const double err = std::abs(x - y) / (rel * larger + absolute);
            if (!(err <= 1.0)) ++outside; // a NaN on either side counts
            worst = std::max(worst, std::isfinite(err) ? err : 1e300);
        }
        std::printf("compare: %zu of %zu channels differ by more than %.3g relative + %.3g absolute (%.3g of the "
                    "brightest tenth's least, %.7g); the largest difference is %.3g of its allowance\n",
                    outside, a.rgb.size(), rel, absolute, floorFraction, brightest, worst);
        return outside ? 1 : 0;
    }
    if (std::strcmp(argv[1], "--finite") == 0 && argc == 4) { //> finite
        const Pfm image = readPfm(argv[2]);
        const double bound = std::stod(argv[3]);
        size_t bad = 0;
        double brightest = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const dvec3 c = image.at(x, y);
                for (int k = 0; k < 3; ++k) bad += !std::isfinite(c[k]) || c[k] < 0;
                brightest = std::max(brightest, 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b);
            }
        std::printf("%dx%d pixels, %zu channel(s) not finite or negative, largest luminance %.6g (bound %.6g)\n",
                    image.width, image.height, bad, brightest, bound);
        if (bad || !(brightest <= bound)) return 1;
        std::printf("finite ok\n");
        return 0;
    } //< finite
    size_t minSamples = 100;
    double tolerance = 1e-3;
    std::optional<double> furnace;
    int subPixelBits = 8;
    for (int i = 3; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--min-samples") == 0) minSamples = std::stoul(argv[i + 1]);
        if (std::strcmp(argv[i], "--tolerance") == 0) tolerance = std::stod(argv[i + 1]);
        if (std::strcmp(argv[i], "--furnace") == 0) furnace = std::stod(argv[i + 1]);
        if (std::strcmp(argv[i], "--subpixel-bits") == 0) subPixelBits = std::stoi(argv[i + 1]);
    }
    const vkt::Scene scene = vkt::loadScene(argv[1]);
    const Pfm image = readPfm(argv[2]);
    const Tracer tracer(scene);

    // The camera ray through pixel (x + 0.5, y + 0.5), from the scene's camera, in double.
    const vkt::test::CameraRays ray(scene.camera, image.width, image.height);
    const dvec3 eye = ray.eye, forward = ray.forward, right = ray.right, up = ray.up;
    const double tanHalf = ray.tanHalf, aspect = ray.aspect;

    if (furnace) { //> furnace
        // Too much light: no pixel above the environment's radiance (plus 1e-3 for the shading's
        // float rounding and the table's fp16 storage). Too little: a perfectly reflective metal
        // (F0 = 1) under a uniform environment reflects exactly its directional albedo E(N.V, r)
        // (the split sum's table is then exact, the prefiltered light a constant), which the
        // double integration of tests/tools/ggx_albedo.hpp gives converged. Each pixel on such a
        // sphere must reach E(N.V, r) L - 0.02 L: the table's own error at its 256 Hammersley
        // samples and 128x128 texels, and the tessellated sphere's normals against the exact
        // sphere's that N.V is taken from, are stated below that (the largest is printed).
        std::vector<double> sum(scene.objects.size()), lo(scene.objects.size(), 1e300), hi(scene.objects.size());
        std::vector<double> expected(scene.objects.size()), worstShort(scene.objects.size());
        std::vector<size_t> count(scene.objects.size());
        size_t bad = 0, dark = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const dvec3 c = image.at(x, y);
                for (int k = 0; k < 3; ++k)
                    if (!std::isfinite(c[k]) || c[k] > *furnace * (1 + 1e-3)) ++bad;
                if ((x | y) & 1) continue; // every other pixel is enough for the statistics
                const dvec3 dir = ray(x + 0.5, y + 0.5);
                if (const auto hit = tracer.trace(eye, dir)) {
                    const size_t o = hit->object;
                    sum[o] += c.g;
                    lo[o] = std::min(lo[o], c.g);
                    hi[o] = std::max(hi[o], c.g);
                    ++count[o];
                    const vkt::PbrMaterial& m = scene.materials[size_t(scene.objects[o].material)];
                    const bool mirror = m.metallic == 1.0f && m.baseColour == glm::vec4(1.0f);
                    if (!mirror || scene.meshes[size_t(scene.objects[o].mesh)].name != "sphere") continue;
                    const dvec3 centre(glm::dmat4(scene.objects[o].transform)[3]);
                    const dvec3 n = glm::normalize(eye + hit->t * dir - centre);
                    const double nv = std::clamp(glm::dot(n, -dir), 0.0, 1.0);
                    const double e = *furnace * vkt::test::directionalAlbedo(nv, double(m.roughness), 16384,
                                                                             vkt::test::Geometry::SchlickImageBased);
                    expected[o] += e;
                    worstShort[o] = std::max(worstShort[o], e - c.g);
                    if (c.g < e - 0.02 * *furnace) ++dark;
                }
            }
        for (size_t o = 0; o < scene.objects.size(); ++o) {
            const vkt::PbrMaterial& m = scene.materials[size_t(scene.objects[o].material)];
            std::printf(
                "roughness %.2f metallic %.2f: mean %.4f min %.4f max %.4f of %.4g (%zu pixels); the directional "
                "albedo in double: mean %.4f, the largest shortfall %.4f\n",
                double(m.roughness), double(m.metallic), count[o] ? sum[o] / double(count[o]) : 0.0, lo[o], hi[o],
                *furnace, count[o], count[o] ? expected[o] / double(count[o]) : 0.0, worstShort[o]);
        }
        if (bad) {
            std::printf("FAIL: %zu channel(s) not finite or brighter than the environment\n", bad);
            return 1;
        }
        if (dark) {
            std::printf("FAIL: %zu pixel(s) darker than the directional albedo allows\n", dark);
            return 1;
        }
        std::printf("furnace ok\n");
        return 0;
    } //< furnace

    // Where to sample: a grid, and the centre and rings of each sphere as the camera sees it.
    std::vector<dvec2> pixels;
    for (int y = 3; y < image.height; y += 6)
        for (int x = 3; x < image.width; x += 6) pixels.push_back({x, y});
    for (size_t o = 0; o < scene.objects.size(); ++o) {
        const vkt::PbrMesh& m = scene.meshes[size_t(scene.objects[o].mesh)];
        if (m.name != "sphere") continue;
        const glm::dmat4 model(scene.objects[o].transform);
        const dvec3 c(model[3]);
        const double radius = glm::length(dvec3(model[0]));
        const dvec3 toEye = glm::normalize(eye - c), a = glm::normalize(glm::cross(toEye, up)),
                    b = glm::cross(a, toEye);
        for (double ring : {0.0, 0.35, 0.7, 1.0}) // angle from the view direction, radians
            for (int k = 0; k < (ring == 0.0 ? 1 : 8); ++k) {
                const double phi = 2 * kPi * k / 8;
                const dvec3 p =
                    c + radius * (std::cos(ring) * toEye + std::sin(ring) * (std::cos(phi) * a + std::sin(phi) * b));
                const dvec3 d = glm::normalize(p - eye);
                const double fx = glm::dot(d, right) / glm::dot(d, forward) / (tanHalf * aspect);
                const double fy = glm::dot(d, up) / glm::dot(d, forward) / tanHalf;
                pixels.push_back({std::floor((fx + 1) * 0.5 * image.width), std::floor((1 - fy) * 0.5 * image.height)});
            }
    }

    size_t compared = 0, texturedCompared = 0, edges = 0, textured = 0, illConditioned = 0, failures = 0;
    double worst = 0;
    auto materialAt = [&](const Hit& h) { return vkt::test::materialAt(scene, h); };
    // The untextured surface a ray through (x, y) hits on `object`, for the conditioning test.
    auto plainSurfaceAt = [&](double x, double y, size_t object) -> std::optional<Surface> {
        const dvec3 dir = ray(x, y);
        const auto h = tracer.trace(eye, dir);
        if (!h || h->object != object) return std::nullopt;
        const vkt::PbrMaterial mat = materialAt(*h);
        const dvec3 n = vkt::test::normalAt(scene, *h);
        return Surface{eye + dir * h->t,      n,   dvec3(mat.baseColour), double(mat.metallic),
                       double(mat.roughness), 1.0, dvec3(mat.emissive)};
    };
    for (const dvec2& px : pixels) {
        if (px.x < 1 || px.y < 1 || px.x >= image.width - 1 || px.y >= image.height - 1) continue;
        const auto hit = tracer.trace(eye, ray(px.x + 0.5, px.y + 0.5));
        if (!hit) continue;
        bool edge = false; // the GPU samples the pixel centre; near an edge a triangle boundary matters
        for (const dvec2 d : {dvec2(-1, 0), dvec2(1, 0), dvec2(0, -1), dvec2(0, 1)}) {
            const auto other = tracer.trace(eye, ray(px.x + 0.5 + d.x, px.y + 0.5 + d.y));
            edge |= !other || other->object != hit->object;
        }
        if (edge) {
            ++edges;
            continue;
        }
        const vkt::SceneObject& object = scene.objects[hit->object];
        const vkt::PbrMesh& mesh = scene.meshes[size_t(object.mesh)];
        const vkt::PbrMaterial material = materialAt(*hit);
        const vkt::PbrVertex* v[3] = {&mesh.vertices[mesh.indices[hit->tri]],
                                      &mesh.vertices[mesh.indices[hit->tri + 1]],
                                      &mesh.vertices[mesh.indices[hit->tri + 2]]};
        const double w0 = 1 - hit->b1 - hit->b2;
        auto lerp = [&](auto member) {
            return w0 * glm::dvec4(member(*v[0])) + hit->b1 * glm::dvec4(member(*v[1])) +
                   hit->b2 * glm::dvec4(member(*v[2]));
        };
        const dvec3 n = vkt::test::normalAt(scene, *hit);
        const dvec2 uv = dvec2(lerp([](const vkt::PbrVertex& q) { return glm::vec4(q.uv, 0, 0); }));
        const dvec4 tan4 = lerp([](const vkt::PbrVertex& q) { return q.tangent; });
        bool uniform = true, anyTexture = false;
        double step = 0; // the 8-bit steps added to every texel (see the bracket below)
        auto texel = [&](int index) -> glm::dvec4 {
            if (index < 0) return glm::dvec4(1.0);
            anyTexture = true;
            const auto t = uniformTexel(scene.images[size_t(index)].pixels, uv);
            if (!t) uniform = false;
            return glm::clamp(t.value_or(glm::dvec4(1.0)) + step / 255.0, 0.0, 1.0);
        };
        auto surfaceAt = [&](double texelStep) {
            step = texelStep;
            Surface s0{eye + ray(px.x + 0.5, px.y + 0.5) * hit->t,
                       n,
                       dvec3(material.baseColour),
                       double(material.metallic),
                       double(material.roughness),
                       1.0,
                       dvec3(material.emissive)};
            const vkt::MaterialTextures& tx = material.textures;
            if (tx.baseColour >= 0) {
                const glm::dvec4 c = texel(tx.baseColour);
                s0.base *= dvec3(srgbDecode(c.r), srgbDecode(c.g), srgbDecode(c.b));
            }
            if (tx.metallicRoughness >= 0) {
                const glm::dvec4 mr = texel(tx.metallicRoughness);
                s0.roughness *= mr.g;
                s0.metallic *= mr.b;
            }
            if (tx.emissive >= 0) {
                const glm::dvec4 e = texel(tx.emissive);
                s0.emissive *= dvec3(srgbDecode(e.r), srgbDecode(e.g), srgbDecode(e.b));
            }
            if (tx.occlusion >= 0)
                s0.occlusion = 1.0 + (texel(tx.occlusion).r - 1.0) * double(material.occlusionStrength);
            if (tx.normal >= 0) { // tangent space: T, B = cross(N, T) * w, N
                dvec3 m = dvec3(texel(tx.normal)) * 2.0 - 1.0;
                m.x *= double(material.normalScale);
                m.y *= double(material.normalScale);
                const dvec3 t = glm::normalize(glm::dmat3(glm::dmat4(object.transform)) * dvec3(tan4));
                const dvec3 tt = glm::normalize(t - n * glm::dot(n, t));
                const dvec3 b = glm::cross(n, tt) * (tan4.w < 0 ? -1.0 : 1.0);
                s0.normal = glm::normalize(tt * m.x + b * m.y + n * m.z);
            }
            return s0;
        };
        const Surface s = surfaceAt(0.0);
        if (!uniform) {
            ++textured;
            continue;
        }
        const dvec3 expected = shade(scene, s, eye);
        // Conditioning: the normal turned by 1e-6 rad both ways about two axes.
        const dvec3 axis1 =
            glm::normalize(glm::cross(s.normal, std::abs(s.normal.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
        const dvec3 axis2 = glm::cross(s.normal, axis1);
        double sensitivity = 0;
        for (const dvec3 d : {axis1, -axis1, axis2, -axis2}) {
            Surface turned = s;
            turned.normal = glm::normalize(s.normal + d * 1e-6);
            const dvec3 e = shade(scene, turned, eye);
            for (int c = 0; c < 3; ++c)
                sensitivity = std::max(sensitivity, std::abs(e[c] - expected[c]) / std::max(expected[c], 1e-6));
        }
        // And the rasterizer's sub-pixel grid: vertices are snapped to 2^-subPixelPrecisionBits of a
        // pixel (at least 4 bits, 8 on lavapipe and the H100), which moves the surface under the
        // pixel centre by up to half that. Where the shading changes by more than half the
        // tolerance over such a shift, no device can be asked to match.
        if (!anyTexture) {
            const double d = std::ldexp(0.5, -subPixelBits);
            for (const dvec2 o : {dvec2(d, 0), dvec2(-d, 0), dvec2(0, d), dvec2(0, -d)}) {
                const auto shifted = plainSurfaceAt(px.x + 0.5 + o.x, px.y + 0.5 + o.y, hit->object);
                if (!shifted) {
                    sensitivity = 1e300;
                    continue;
                }
                const dvec3 e = shade(scene, *shifted, eye);
                for (int c = 0; c < 3; ++c)
                    sensitivity =
                        std::max(sensitivity, 0.2 * std::abs(e[c] - expected[c]) / std::max(expected[c], 1e-6));
            }
        }
        if (sensitivity > tolerance * 0.1) {
            ++illConditioned;
            continue;
        }
        // A value from an 8-bit texture is known to one step: the GPU's sRGB decode and its mip
        // chain (blitted, so decoded, filtered and encoded again) may each differ from the exact
        // conversion by that much. Textured pixels are compared against the bracket of the
        // reference at every texel one step down and one step up.
        dvec3 lo = expected, hi = expected;
        if (anyTexture) {
            for (double d : {-1.0, 1.0}) {
                const dvec3 e = shade(scene, surfaceAt(d), eye);
                lo = glm::min(lo, e);
                hi = glm::max(hi, e);
            }
            ++texturedCompared;
        }
        const dvec3 gpu = image.at(int(px.x), int(px.y));
        ++compared;
        for (int c = 0; c < 3; ++c) {
            const double outside = std::max({lo[c] - gpu[c], gpu[c] - hi[c], 0.0});
            const double err = outside / std::max(expected[c], 1e-4);
            worst = std::max(worst, err);
            if (!(err <= tolerance)) {
                if (failures++ < 10)
                    std::printf("pixel (%d, %d) %s channel %d: GPU %.7g, reference %.7g (relative error %.3g)\n",
                                int(px.x), int(px.y), object.name.c_str(), c, gpu[c], expected[c], err);
            }
        }
    }
    std::printf("compared %zu pixels, %zu of them textured (skipped: %zu at edges, %zu on non-uniform texels, %zu "
                "ill-conditioned); "
                "largest relative error %.3g, tolerance %.3g\n",
                compared, texturedCompared, edges, textured, illConditioned, worst, tolerance);
    if (compared < minSamples) {
        std::printf("FAIL: fewer than %zu pixels compared\n", minSamples);
        return 1;
    }
    if (failures) {
        std::printf("FAIL: %zu channel(s) outside the tolerance\n", failures);
        return 1;
    }
    std::printf("reference ok\n");
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "pbr_reference: %s\n", e.what());
    return 1;
}
