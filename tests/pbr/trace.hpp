// Tests: chapter 10's scene as the GPU draws it, traced in double: the camera ray through a pixel
// centre, and the nearest of the scene's triangles it hits (for tests/pbr/reference.cpp and
// tests/pbr/ibl_reference.cpp).
#pragma once

#include "scene.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <cmath>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

namespace vkt::test {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

inline double srgbDecode(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

struct Hit {
    double t = 1e300;
    size_t object = 0;
    uint32_t tri = 0;
    double b1 = 0, b2 = 0;
};

class Tracer {
  public:
    explicit Tracer(const vkt::Scene& scene) : scene_(scene) {
        for (const vkt::SceneObject& o : scene.objects) {
            const vkt::PbrMesh& m = scene.meshes[size_t(o.mesh)];
            const glm::dmat4 model(o.transform);
            std::vector<dvec3> p;
            dvec3 centre(0);
            for (const vkt::PbrVertex& v : m.vertices) p.push_back(dvec3(model * dvec4(dvec3(v.position), 1.0)));
            for (const dvec3& q : p) centre += q / double(p.size());
            double radius = 0;
            for (const dvec3& q : p) radius = std::max(radius, glm::length(q - centre));
            world_.push_back(std::move(p));
            bounds_.push_back({centre, radius});
        }
    }

    std::optional<Hit> trace(const dvec3& origin, const dvec3& dir) const {
        Hit best;
        bool any = false;
        for (size_t o = 0; o < world_.size(); ++o) {
            const dvec3 oc = origin - bounds_[o].first;
            const double b = glm::dot(oc, dir), c = glm::dot(oc, oc) - bounds_[o].second * bounds_[o].second * 1.0001;
            if (b * b - c < 0) continue;
            const std::vector<uint32_t>& idx = scene_.meshes[size_t(scene_.objects[o].mesh)].indices;
            for (uint32_t t = 0; t + 2 < idx.size(); t += 3) {
                const dvec3 &a = world_[o][idx[t]], &e1 = world_[o][idx[t + 1]] - a, &e2 = world_[o][idx[t + 2]] - a;
                const dvec3 pv = glm::cross(dir, e2);
                const double det = glm::dot(e1, pv);
                if (std::abs(det) < 1e-300) continue;
                const dvec3 tv = origin - a;
                const double u = glm::dot(tv, pv) / det;
                if (u < 0 || u > 1) continue;
                const dvec3 qv = glm::cross(tv, e1);
                const double v = glm::dot(dir, qv) / det;
                if (v < 0 || u + v > 1) continue;
                const double dist = glm::dot(e2, qv) / det;
                if (dist > 1e-9 && dist < best.t) {
                    best = {dist, o, t, u, v};
                    any = true;
                }
            }
        }
        return any ? std::optional(best) : std::nullopt;
    }

  private:
    const vkt::Scene& scene_;
    std::vector<std::vector<dvec3>> world_;
    std::vector<std::pair<dvec3, double>> bounds_;
};

// A texel of a material's image, or nothing when the texels around it (radius 8) differ: there
// the GPU's filtering blends neighbours and the reference would need its exact footprint.
inline std::optional<glm::dvec4> uniformTexel(const vkt::Image8& image, dvec2 uv) {
    const int w = int(image.width), h = int(image.height);
    const int x = int(std::floor((uv.x - std::floor(uv.x)) * w)), y = int(std::floor((uv.y - std::floor(uv.y)) * h));
    const uint8_t* centre = &image.rgba[(size_t(y) * size_t(w) + size_t(x)) * 4];
    for (int dy = -8; dy <= 8; ++dy)
        for (int dx = -8; dx <= 8; ++dx) {
            const int sx = std::clamp(x + dx, 0, w - 1), sy = std::clamp(y + dy, 0, h - 1);
            if (std::memcmp(&image.rgba[(size_t(sy) * size_t(w) + size_t(sx)) * 4], centre, 4) != 0)
                return std::nullopt;
        }
    return glm::dvec4(centre[0], centre[1], centre[2], centre[3]) / 255.0;
}

// The material of the triangle a hit is on: the object's, else its submesh's, else glTF's default.
inline vkt::PbrMaterial materialAt(const vkt::Scene& scene, const Hit& h) {
    const vkt::SceneObject& o = scene.objects[h.object];
    int index = -1;
    for (const vkt::PbrSubmesh& sm : scene.meshes[size_t(o.mesh)].submeshes)
        if (h.tri >= sm.firstIndex && h.tri < sm.firstIndex + sm.indexCount) index = vkt::materialIndex(o, sm);
    return index >= 0 ? scene.materials[size_t(index)] : vkt::PbrMaterial{};
}

// The hit's normal in world space: the vertex normals interpolated, as the rasterizer does.
inline dvec3 normalAt(const vkt::Scene& scene, const Hit& h) {
    const vkt::SceneObject& o = scene.objects[h.object];
    const vkt::PbrMesh& m = scene.meshes[size_t(o.mesh)];
    const dvec3 n0(m.vertices[m.indices[h.tri]].normal), n1(m.vertices[m.indices[h.tri + 1]].normal),
        n2(m.vertices[m.indices[h.tri + 2]].normal);
    const glm::dmat3 nm = glm::inverseTranspose(glm::dmat3(glm::dmat4(o.transform)));
    return glm::normalize(nm * ((1 - h.b1 - h.b2) * n0 + h.b1 * n1 + h.b2 * n2));
}

// The ray through pixel (px, py) of a width x height image from the scene's camera (+Y up, as the
// chapter's projection maps it).
struct CameraRays {
    dvec3 eye, forward, right, up;
    double tanHalf, aspect;
    int width, height;
    CameraRays(const vkt::Camera& cam, int w, int h)
        : eye(cam.position), forward(glm::normalize(dvec3(cam.target) - eye)),
          right(glm::normalize(glm::cross(forward, dvec3(cam.up)))), up(glm::cross(right, forward)),
          tanHalf(std::tan(double(cam.fovY) / 2)), aspect(double(w) / h), width(w), height(h) {}
    dvec3 operator()(double px, double py) const {
        const double nx = 2.0 * px / width - 1.0, ny = 1.0 - 2.0 * py / height;
        return glm::normalize(forward + right * (nx * tanHalf * aspect) + up * (ny * tanHalf));
    }
};

} // namespace vkt::test
