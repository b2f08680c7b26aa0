#include "app.hpp"
#include "error.hpp"
#include "geometry.hpp"
#include "gltf_reader.hpp"
#include "scene.hpp"
#include "scene_json.hpp"
#include "texture.hpp"
#include "untrusted.hpp"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <sys/stat.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <span>

namespace vkt {

namespace {

constexpr uint64_t kMaxGltfBytes = uint64_t(512) << 20; // a .gltf, a .glb or a file one names
// The JSON of a glTF is parsed twice (checkBufferViews in gltf_reader.cpp, then tinygltf) and holds no bulk data
// except data: URIs; 64 MiB of it is seconds of parsing.
constexpr uint64_t kMaxGltfJsonBytes = uint64_t(64) << 20;
// The pixels of all a model's images have a bound (as its elements do, gltf_reader.hpp): 1 GiB
// of RGBA8.
constexpr uint64_t kMaxModelPixels = uint64_t(1) << 28;

//> gltf-images
// tinygltf hands every image's bytes (from a file, a data URI or a buffer view) to this callback;
// chapter 08's decoder checks and decodes them. The RGBA8 result goes into tinygltf's image.
struct ImageLoading {
    const std::string& file;
    uint64_t pixels = 0; // decoded so far: many images may name one small, well-compressed buffer
};
bool decodeGltfImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                     const unsigned char* bytes, int size, void* userData) {
    ImageLoading& loading = *static_cast<ImageLoading*>(userData);
    try { // no exception may leave a callback through tinygltf: a failure or a stop is returned
        throwIfStopRequested();
        const Image8 pixels = decodeImage(loading.file + ": images[" + std::to_string(index) + "]",
                                          std::span<const uint8_t>(bytes, size_t(size)));
        loading.pixels += uint64_t(pixels.width) * pixels.height;
        if (loading.pixels > kMaxModelPixels)
            throw Error("images[" + std::to_string(index) + "]: the model's images hold more than " +
                        std::to_string(kMaxModelPixels >> 20) + " Mpixel in all");
        image->width = int(pixels.width);
        image->height = int(pixels.height);
        image->component = 4;
        image->bits = 8;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        image->image = pixels.rgba;
        return true;
    } catch (const Error& e) {
        if (err) *err += e.what();
    } catch (const StopRequested&) {
        if (err) *err += "stopped by a signal";
    } catch (const std::bad_alloc&) {
        if (err) *err += "images[" + std::to_string(index) + "]: not enough memory to decode it";
    }
    return false;
}
//< gltf-images

glm::mat4 nodeTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) return glm::mat4(glm::make_mat4(node.matrix.data()));
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3) m = glm::translate(m, glm::vec3(glm::make_vec3(node.translation.data())));
    if (node.rotation.size() == 4) // glTF stores x, y, z, w; glm's constructor takes w first
        m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                                      float(node.rotation[2])));
    if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(glm::make_vec3(node.scale.data())));
    return m;
}

//> gltf-files
// tinygltf opens the files a model names through these: the same checks as the model itself (a
// FIFO or a folder is refused with its reason, never opened), the same size limit, no expansion
// of ~ or $VARIABLES in a name.
bool fileExists(const std::string& path, void*) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0; // whatever it is; readWholeFile says what is wrong with it
}
std::string expandFilePath(const std::string& path, void*) {
    return path;
}
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    try { // no exception may leave a callback through tinygltf: a failure or a stop is returned
        *out = readFileBytes(path, "file", kMaxGltfBytes);
        return true;
    } catch (const Error& e) {
        if (err) *err = e.what();
    } catch (const StopRequested&) {
        if (err) *err = "stopped by a signal";
    }
    return false;
}
//< gltf-files

bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

} // namespace

//> load-gltf
Model loadGltf(const std::string& path) {
    const std::vector<uint8_t> bytes = readFileBytes(path, "model", kMaxGltfBytes);
    tinygltf::Model g;
    const GltfReader r(path, g);
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    const std::span<const uint8_t> json = binary ? splitGlb(r, bytes).json : std::span<const uint8_t>(bytes);
    if (json.size() > kMaxGltfJsonBytes)
        r.fail("JSON", std::to_string(json.size()) + " bytes of JSON, more than the " +
                           std::to_string(kMaxGltfJsonBytes >> 20) + " MiB read here");
    checkBufferViews(r, parseJson("model", path, json));
    throwIfStopRequested();

    tinygltf::TinyGLTF loader;
    ImageLoading loading{path};
    loader.SetImageLoader(decodeGltfImage, &loading);
    loader.SetFsCallbacks({fileExists, expandFilePath, readWholeFile, nullptr, nullptr});
    std::string err, warn;
    const std::string base = std::filesystem::path(path).parent_path().string();
    bool ok = false;
    try { // tinygltf reports through err, but a few of its paths throw (std::vector::at, allocation)
        ok = binary ? loader.LoadBinaryFromMemory(&g, &err, &warn, bytes.data(), unsigned(bytes.size()), base)
                    : loader.LoadASCIIFromString(&g, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                 unsigned(bytes.size()), base);
    } catch (const std::bad_alloc&) {
        r.fail("tinygltf", "not enough memory to load it");
    } catch (const std::exception& e) {
        r.fail("tinygltf", "the loader failed: " + printable(e.what(), 300));
    }
    auto firstLine = [](std::string s) {
        while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
        const size_t nl = s.find('\n');
        return nl == std::string::npos ? s : s.substr(0, nl); // the JSON was parsed above: no syntax error here
    };
    throwIfStopRequested(); // a stop while tinygltf read a file it names
    if (!ok)
        throw Error("model " + printable(path, 300) + ": " +
                    (err.empty() ? "cannot parse it" : printable(firstLine(err), 300)));
    Model model; // each line of tinygltf's warnings a note, read once (not copied again per line)
    for (size_t at = 0, end; at < warn.size(); at = end + 1) {
        end = std::min(warn.find('\n', at), warn.size());
        if (const std::string line = firstLine(warn.substr(at, end - at)); !line.empty())
            model.notes.push_back(printable(line, 300));
    }

    // What this chapter does not draw is named, never ignored.
    for (const std::string& ext : g.extensionsRequired)
        r.fail("extensionsRequired",
               "the extension " + printable(ext) + " is required and this chapter does not support it");
    if (!g.skins.empty())
        r.fail("skins", "skinned meshes are not supported (" + std::to_string(g.skins.size()) + " skins)");
    // An error that tinygltf worked around (then dropping a material's textures, say) is refused.
    if (!err.empty()) r.fail("tinygltf", printable(firstLine(err), 300));
    for (const std::string& ext : g.extensionsUsed)
        model.notes.push_back("extension " + printable(ext) + " is used and ignored");
    if (!g.animations.empty()) model.notes.push_back(std::to_string(g.animations.size()) + " animation(s) not played");

    for (size_t i = 0; i < g.images.size(); ++i) // tinygltf only warns about an image it could not read
        if (g.images[i].image.empty() || g.images[i].width <= 0 || g.images[i].height <= 0)
            r.fail("images[" + std::to_string(i) + "]" + (g.images[i].uri.empty() ? "" : " " + quote(g.images[i].uri)),
                   "cannot be loaded" + (warn.empty() ? std::string() : ": " + printable(firstLine(warn), 300)));
    for (const tinygltf::Image& image : g.images)
        model.images.push_back({path + ": " + (image.uri.empty() ? image.name : image.uri),
                                Image8{uint32_t(image.width), uint32_t(image.height), image.image}});
    auto texture = [&](int index, const std::string& where) -> int {
        if (index < 0) return -1;
        if (size_t(index) >= g.textures.size()) r.fail(where, "texture " + std::to_string(index) + " does not exist");
        const int source = g.textures[size_t(index)].source;
        if (source < 0 || size_t(source) >= model.images.size()) r.fail(where, "its texture has no image");
        return source;
    };
    for (size_t i = 0; i < g.materials.size(); ++i) {
        const tinygltf::Material& m = g.materials[i];
        const std::string at = "materials[" + std::to_string(i) + "]";
        const auto& pbr = m.pbrMetallicRoughness;
        PbrMaterial p;
        p.name = m.name.empty() ? at : m.name;
        if (pbr.baseColorFactor.size() != 4) r.fail(at, "pbrMetallicRoughness.baseColorFactor: not 4 numbers");
        if (const std::string e =
                firstOutOfRange({// each in its range (geometry.hpp), as the file gives it
                                 {"pbrMetallicRoughness.baseColorFactor", pbr.baseColorFactor, kFractionRange},
                                 {"pbrMetallicRoughness.metallicFactor", {pbr.metallicFactor}, kFractionRange},
                                 {"pbrMetallicRoughness.roughnessFactor", {pbr.roughnessFactor}, kFractionRange},
                                 {"emissiveFactor", m.emissiveFactor, kEmissiveRange},
                                 {"normalTexture.scale", {m.normalTexture.scale}, kNormalScaleRange},
                                 {"occlusionTexture.strength", {m.occlusionTexture.strength}, kFractionRange},
                                 {"alphaCutoff", {m.alphaCutoff}, kFractionRange}});
            !e.empty())
            r.fail(at, e);
        for (int c = 0; c < 4; ++c) p.baseColour[c] = float(pbr.baseColorFactor[size_t(c)]);
        p.metallic = float(pbr.metallicFactor);
        p.roughness = float(pbr.roughnessFactor);
        for (int c = 0; c < 3 && m.emissiveFactor.size() == 3; ++c) p.emissive[c] = float(m.emissiveFactor[size_t(c)]);
        p.normalScale = float(m.normalTexture.scale);
        p.occlusionStrength = float(m.occlusionTexture.strength);
        p.alphaMode = m.alphaMode == "MASK"    ? AlphaMode::Mask
                      : m.alphaMode == "BLEND" ? AlphaMode::Blend
                                               : AlphaMode::Opaque;
        p.alphaCutoff = float(m.alphaCutoff);
        p.doubleSided = m.doubleSided;
        p.textures = {
            texture(pbr.baseColorTexture.index, at + ".pbrMetallicRoughness.baseColorTexture"),
            texture(pbr.metallicRoughnessTexture.index, at + ".pbrMetallicRoughness.metallicRoughnessTexture"),
            texture(m.normalTexture.index, at + ".normalTexture"),
            texture(m.occlusionTexture.index, at + ".occlusionTexture"),
            texture(m.emissiveTexture.index, at + ".emissiveTexture")};
        for (int set : {pbr.baseColorTexture.texCoord, pbr.metallicRoughnessTexture.texCoord, m.normalTexture.texCoord,
                        m.occlusionTexture.texCoord, m.emissiveTexture.texCoord})
            if (set != 0)
                model.notes.push_back(at + ": a texture uses TEXCOORD_" + std::to_string(set) + "; TEXCOORD_0 is used");
        model.materials.push_back(p);
    }

    for (size_t mi = 0; mi < g.meshes.size(); ++mi) {
        PbrMesh mesh;
        mesh.name = g.meshes[mi].name.empty() ? "meshes[" + std::to_string(mi) + "]" : g.meshes[mi].name;
        bool needTangents = false;
        for (size_t pi = 0; pi < g.meshes[mi].primitives.size(); ++pi) {
            throwIfStopRequested();
            const tinygltf::Primitive& prim = g.meshes[mi].primitives[pi];
            const std::string at = "meshes[" + std::to_string(mi) + "].primitives[" + std::to_string(pi) + "]";
            if (!prim.targets.empty()) r.fail(at, "morph targets are not supported");
            const int mode = prim.mode == -1 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
            if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                mode != TINYGLTF_MODE_TRIANGLE_FAN)
                r.fail(at, "mode " + std::to_string(prim.mode) +
                               " is points or lines; triangles, strips and fans (4, 5, 6) are drawn here");
            auto attribute = [&](const char* name) {
                const auto it = prim.attributes.find(name);
                return it == prim.attributes.end() ? -1 : it->second;
            };
            if (attribute("POSITION") < 0) r.fail(at, "has no POSITION attribute");
            const auto positions = r.floats(attribute("POSITION"), at + ".attributes.POSITION", 3, 3);
            const size_t n = positions.size();
            auto optional = [&](const char* name, int minC, int maxC) {
                const int index = attribute(name);
                if (index < 0) return std::vector<glm::vec4>{};
                return r.floats(index, at + ".attributes." + name, minC, maxC, n);
            };
            const auto normals = optional("NORMAL", 3, 3), uvs = optional("TEXCOORD_0", 2, 2),
                       tangents = optional("TANGENT", 4, 4);
            std::vector<uint32_t> idx;
            if (prim.indices >= 0)
                idx = r.indices(prim.indices, at + ".indices");
            else
                for (uint32_t i = 0; i < n; ++i) idx.push_back(i);
            //> strips-and-fans
            // Strips and fans become lists: strip triangle i is (i, i+1, i+2), every other one
            // reversed to keep the winding; fan triangle i is (0, i+1, i+2).
            if (mode != TINYGLTF_MODE_TRIANGLES) {
                if (idx.size() < 3) r.fail(at, "a strip or fan of fewer than 3 vertices");
                std::vector<uint32_t> list;
                for (size_t i = 0; i + 2 < idx.size(); ++i) {
                    if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
                        list.insert(list.end(), {idx[0], idx[i + 1], idx[i + 2]});
                    else if (i % 2 == 0)
                        list.insert(list.end(), {idx[i], idx[i + 1], idx[i + 2]});
                    else
                        list.insert(list.end(), {idx[i + 1], idx[i], idx[i + 2]});
                }
                idx = std::move(list);
            }
            //< strips-and-fans
            if (idx.size() % 3 != 0)
                r.fail(at, std::to_string(idx.size()) + " indices is not a whole number of triangles");
            for (size_t i = 0; i < idx.size(); ++i)
                if (idx[i] >= n)
                    r.fail(at + ".indices", "index " + std::to_string(idx[i]) + " at position " + std::to_string(i) +
                                                " is out of range (" + std::to_string(n) + " vertices)");
            const uint32_t first = uint32_t(mesh.vertices.size());
            for (size_t v = 0; v < n; ++v) {
                if (!finite(positions[v]))
                    r.fail(at + ".attributes.POSITION", "element " + std::to_string(v) + " is not finite");
                mesh.vertices.push_back({glm::vec3(positions[v]),
                                         normals.empty() ? glm::vec3(0) : glm::vec3(normals[v]),
                                         uvs.empty() ? glm::vec2(0) : glm::vec2(uvs[v]),
                                         tangents.empty() ? glm::vec4(1, 0, 0, 1) : tangents[v]});
            }
            if (normals.empty()) { // area-weighted face normals, as chapter 09 does for OBJ
                for (size_t i = 0; i < idx.size(); i += 3) {
                    PbrVertex *a = &mesh.vertices[first + idx[i]], *b = &mesh.vertices[first + idx[i + 1]],
                              *c = &mesh.vertices[first + idx[i + 2]];
                    const glm::vec3 fn = glm::cross(b->position - a->position, c->position - a->position);
                    for (PbrVertex* p : {a, b, c}) p->normal += fn;
                }
                model.notes.push_back(at + ": no normals; computed from the faces");
            }
            const PbrSubmesh sub{uint32_t(mesh.indices.size()), uint32_t(idx.size()), prim.material};
            if (prim.material >= int(model.materials.size()))
                r.fail(at, "material " + std::to_string(prim.material) + " does not exist");
            for (uint32_t i : idx) mesh.indices.push_back(first + i);
            mesh.submeshes.push_back(sub);
            if (tangents.empty() && prim.material >= 0 && model.materials[size_t(prim.material)].textures.normal >= 0)
                needTangents = true;
        }
        if (mesh.indices.empty())
            r.fail("meshes[" + std::to_string(mi) + "]",
                   "has no triangles (no primitives, or \"primitives\" is not an array)");
        for (PbrVertex& v : mesh.vertices) // the shader normalizes; a zero normal stays zero and is guarded there
            if (glm::length(v.normal) > 0.0f) v.normal = glm::normalize(v.normal);
        if (needTangents) computeTangents(mesh);
        computeBounds(mesh);
        model.meshes.push_back(std::move(mesh));
    }

    // The node hierarchy of the default scene (or of every root, when the file names none).
    std::vector<int> roots;
    if (!g.scenes.empty()) {
        const int s = g.defaultScene >= 0 && size_t(g.defaultScene) < g.scenes.size() ? g.defaultScene : 0;
        roots = g.scenes[size_t(s)].nodes;
    } else {
        for (size_t i = 0; i < g.nodes.size(); ++i) roots.push_back(int(i));
    }
    size_t visits = 0;
    std::function<void(int, const glm::mat4&, int)> visit = [&](int index, const glm::mat4& parent, int depth) {
        if (index < 0 || size_t(index) >= g.nodes.size())
            r.fail("nodes", "node " + std::to_string(index) + " does not exist");
        if (depth > 64) r.fail("nodes", "the hierarchy is deeper than 64 levels (a cycle?)");
        if (++visits > kMaxObjects) // nodes that name a child twice double the count at each level
            r.fail("nodes", "the scene's hierarchy places more than " + std::to_string(kMaxObjects) +
                                " node instances (a node that names its children more than once?)");
        if (visits % 1024 == 0) throwIfStopRequested();
        const tinygltf::Node& node = g.nodes[size_t(index)];
        const glm::mat4 world = parent * nodeTransform(node);
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model.meshes.size())
                r.fail("nodes[" + std::to_string(index) + "]", "mesh does not exist");
            model.instances.push_back({node.mesh, world});
        }
        for (int child : node.children) visit(child, world, depth + 1);
    };
    for (int root : roots) visit(root, glm::mat4(1.0f), 0);
    if (model.instances.empty()) r.fail("nodes", "no node of its scene has a mesh");
    return model;
}
//< load-gltf

} // namespace vkt
