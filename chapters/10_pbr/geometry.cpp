#include "geometry.hpp"

#include "app.hpp"
#include "error.hpp"
#include "model.hpp"
#include "scene.hpp"
#include "texture.hpp"
#include "untrusted.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace vkt {

namespace {
constexpr double kPi = 3.14159265358979323846;

// A unit vector perpendicular to unit n.
glm::vec3 anyPerpendicular(glm::vec3 n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

PbrMesh finish(PbrMesh mesh, const std::string& name) {
    mesh.name = name;
    mesh.submeshes = {{0, uint32_t(mesh.indices.size()), -1}};
    computeTangents(mesh);
    computeBounds(mesh);
    return mesh;
}
} // namespace

//> sphere
// Rings of latitude from the north pole (v = 0) to the south (v = 1); u runs east around +Y. Each
// vertex's normal is its exact position on the unit sphere (computed in double), so the
// interpolated normal of a pixel is as close to the true one as the tessellation allows. The
// seam repeats a column of vertices with u = 1 rather than 0.
PbrMesh makeSphere(uint32_t segments) {
    const uint32_t around = std::max(segments, 3u), rings = std::max(segments / 2, 2u);
    PbrMesh m;
    for (uint32_t j = 0; j <= rings; ++j) {
        const double theta = kPi * j / rings;
        for (uint32_t i = 0; i <= around; ++i) {
            const double phi = 2 * kPi * i / around;
            const glm::dvec3 p{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
            m.vertices.push_back({glm::vec3(p), glm::vec3(p), {float(i) / around, float(j) / rings}, {}});
        }
    }
    for (uint32_t j = 0; j < rings; ++j)
        for (uint32_t i = 0; i < around; ++i) {
            const uint32_t a = j * (around + 1) + i, b = a + around + 1; // b is below a
            // Counter-clockwise seen from outside; the pole rows would give zero-area triangles.
            if (j != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
            if (j != rings - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
        }
    return finish(std::move(m), "sphere");
}
//< sphere

PbrMesh makePlane() {
    PbrMesh m;
    const glm::vec3 n{0, 1, 0};
    m.vertices = {{{-1, 0, -1}, n, {0, 0}, {}},
                  {{-1, 0, 1}, n, {0, 1}, {}},
                  {{1, 0, 1}, n, {1, 1}, {}},
                  {{1, 0, -1}, n, {1, 0}, {}}};
    m.indices = {0, 1, 2, 2, 3, 0};
    return finish(std::move(m), "plane");
}

PbrMesh makeCube() {
    PbrMesh m;
    // Each face: its normal, and the directions of u and v on it.
    const glm::vec3 faces[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
                                   {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
                                   {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}}};
    for (const auto& f : faces) {
        const uint32_t first = uint32_t(m.vertices.size());
        for (const glm::vec2 uv : {glm::vec2(0, 0), glm::vec2(0, 1), glm::vec2(1, 1), glm::vec2(1, 0)}) {
            const glm::vec3 p = f[0] + f[1] * (uv.x * 2 - 1) + f[2] * (uv.y * 2 - 1);
            m.vertices.push_back({p, f[0], uv, {}});
        }
        m.indices.insert(m.indices.end(), {first, first + 1, first + 2, first + 2, first + 3, first});
    }
    return finish(std::move(m), "cube");
}

void computeBounds(PbrMesh& mesh) {
    if (mesh.vertices.empty()) return;
    mesh.boundsMin = mesh.boundsMax = mesh.vertices[0].position;
    for (const PbrVertex& v : mesh.vertices) {
        mesh.boundsMin = glm::min(mesh.boundsMin, v.position);
        mesh.boundsMax = glm::max(mesh.boundsMax, v.position);
    }
}

void computeTangents(PbrMesh& mesh) {
    std::vector<glm::dvec3> tan(mesh.vertices.size(), glm::dvec3(0)), bitan(mesh.vertices.size(), glm::dvec3(0));
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const uint32_t ia = mesh.indices[i], ib = mesh.indices[i + 1], ic = mesh.indices[i + 2];
        const PbrVertex &a = mesh.vertices[ia], &b = mesh.vertices[ib], &c = mesh.vertices[ic];
        const glm::dvec3 e1 = glm::dvec3(b.position - a.position), e2 = glm::dvec3(c.position - a.position);
        const glm::dvec2 d1 = glm::dvec2(b.uv - a.uv), d2 = glm::dvec2(c.uv - a.uv);
        const double det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-20)) continue; // collapsed UVs: no direction of u on this triangle
        //> tangent-solve
        // Solve e = T du + B dv for both edges; the sums weight each triangle by its UV area.
        const glm::dvec3 t = (e1 * d2.y - e2 * d1.y) / det, bt = (e2 * d1.x - e1 * d2.x) / det;
        //< tangent-solve
        for (uint32_t v : {ia, ib, ic}) {
            tan[v] += t;
            bitan[v] += bt;
        }
    }
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const glm::dvec3 n = glm::dvec3(mesh.vertices[v].normal);
        glm::dvec3 t = tan[v] - n * glm::dot(n, tan[v]);
        const double len = glm::length(t);
        if (!(len > 1e-12)) {
            mesh.vertices[v].tangent = {anyPerpendicular(glm::vec3(n)), 1.0f};
            continue;
        }
        t /= len;
        // A normal map's +Y (green) points up the image, towards decreasing v, as glTF's and
        // OpenGL-style maps expect: w says whether cross(N, T) is that way.
        const double w = glm::dot(glm::cross(n, t), -bitan[v]) < 0.0 ? -1.0 : 1.0;
        mesh.vertices[v].tangent = {glm::vec3(t), float(w)};
    }
    mesh.tangentsComputed = true;
}

//> obj-model
// Chapter 09's OBJ mesh, with its materials mapped to metallic-roughness: Kd is the base colour,
// Pr and Pm roughness and metallic, Ke the emission. A material without Pr (tinyobjloader reads it
// as 0) gets its roughness from the Phong exponent Ns instead: sqrt(2 / (Ns + 2)), Walter et al.'s
// Beckmann width for that exponent, taken as the perceptual roughness, which the shading squares
// (docs/10_pbr_scenes.md says what that gives).
Model loadObjModel(const std::string& path) {
    const Mesh obj = loadObj(path);
    Model model;
    PbrMesh mesh;
    mesh.name = std::filesystem::path(path).filename().string();
    for (const Vertex& v : obj.vertices) mesh.vertices.push_back({v.position, v.normal, v.uv, {1, 0, 0, 1}});
    mesh.indices = obj.indices;
    for (const Submesh& s : obj.submeshes) mesh.submeshes.push_back({s.firstIndex, s.indexCount, s.material});
    auto image = [&](const std::string& file) -> int {
        if (file.empty()) return -1;
        for (size_t i = 0; i < model.images.size(); ++i)
            if (model.images[i].name == file) return int(i);
        model.images.push_back({file, loadImageFile(file)});
        return int(model.images.size() - 1);
    };
    // The record's PBR extension of MTL; tinyobjloader's defaults where the file has none. Each
    // value in its range (Kd is loadObj's), or the model is refused naming it.
    for (const tinyobj::material_t& m : obj.mtlRecords) {
        if (const std::string problem =
                firstOutOfRange({{"Pm", {m.metallic}, kFractionRange},
                                 {"Pr", {m.roughness}, kFractionRange},
                                 {"Ns", {m.shininess}, kShininessRange},
                                 {"Ke", {m.emission[0], m.emission[1], m.emission[2]}, kEmissiveRange}});
            !problem.empty())
            throw Error("model " + printable(path, 300) + ": material " + quote(m.name) + ": " + problem);
        PbrMaterial p;
        p.name = m.name;
        p.baseColour = {m.diffuse[0], m.diffuse[1], m.diffuse[2], 1.0f};
        p.metallic = m.metallic;
        p.roughness = m.roughness > 0.0f ? m.roughness : float(std::sqrt(2.0 / (double(m.shininess) + 2.0)));
        p.emissive = glm::vec3(m.emission[0], m.emission[1], m.emission[2]);
        p.textures.baseColour = image(mtlTexturePath(obj.mtlFolder, m.diffuse_texname));
        p.textures.normal =
            image(mtlTexturePath(obj.mtlFolder, !m.normal_texname.empty() ? m.normal_texname : m.bump_texname));
        if (!m.roughness_texname.empty() || !m.metallic_texname.empty())
            model.notes.push_back("material " + quote(m.name) +
                                  ": map_Pr and map_Pm are not read (glTF's packed texture is)");
        model.materials.push_back(p);
    }
    computeTangents(mesh);
    computeBounds(mesh);
    model.meshes.push_back(std::move(mesh));
    model.instances.push_back({0, glm::mat4(1.0f)});
    return model;
}
//< obj-model

std::string materialProblem(const PbrMaterial& m) {
    const glm::vec4 c = m.baseColour;
    const glm::vec3 e = m.emissive;
    return firstOutOfRange({{"base colour", {c.r, c.g, c.b}, kFractionRange},
                            {"alpha", {c.a}, kFractionRange},
                            {"metallic", {m.metallic}, kFractionRange},
                            {"roughness", {m.roughness}, kFractionRange},
                            {"emissive", {e.r, e.g, e.b}, kEmissiveRange},
                            {"normal scale", {m.normalScale}, kNormalScaleRange},
                            {"occlusion strength", {m.occlusionStrength}, kFractionRange},
                            {"alpha cutoff", {m.alphaCutoff}, kFractionRange}});
}

Model loadModel(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext != ".obj" && ext != ".gltf" && ext != ".glb")
        throw Error("model " + printable(path, 300) + ": expected a .obj, .gltf or .glb file");
    Model model = ext == ".obj" ? loadObjModel(path) : loadGltf(path);
    for (const std::string& note : model.notes) warn("model " + printable(path, 300) + ": " + note);
    return model;
}

Scene modelScene(const std::string& defaultScene, const std::string& modelPath) {
    Scene scene = loadScene(defaultScene, nullptr);
    scene.file = modelPath;
    scene.objects.clear();
    scene.meshes.clear();
    scene.materials.clear();
    scene.images.clear();
    Model model = loadModel(modelPath);
    scene.meshes = std::move(model.meshes);
    scene.materials = std::move(model.materials);
    scene.images = std::move(model.images);
    // Frame the model: its bounds (through each instance's transform) fill the view.
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const ModelInstance& i : model.instances) {
        const PbrMesh& m = scene.meshes[size_t(i.mesh)];
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner{c & 1 ? m.boundsMax.x : m.boundsMin.x, c & 2 ? m.boundsMax.y : m.boundsMin.y,
                                   c & 4 ? m.boundsMax.z : m.boundsMin.z};
            const glm::vec3 p = glm::vec3(i.transform * glm::vec4(corner, 1.0f));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        scene.objects.push_back({modelPath, i.mesh, -1, i.transform});
    }
    // Centre it at the origin with a radius of 1, where the default scene's camera looks.
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-6f);
    const glm::mat4 fit =
        glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / radius)) * glm::translate(glm::mat4(1.0f), -centre);
    for (SceneObject& o : scene.objects) o.transform = fit * o.transform;
    const glm::vec3 dir = glm::normalize(scene.camera.position - scene.camera.target);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.position = dir * (1.2f / std::sin(scene.camera.fovY * 0.5f));
    scene.camera.nearPlane = 0.01f;
    scene.camera.farPlane = 100.0f;
    return scene;
}

} // namespace vkt
