#include "app.hpp"
#include "error.hpp"
#include "geometry.hpp"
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
// The JSON of a glTF is parsed twice (the checks below, then tinygltf) and holds no bulk data
// except data: URIs; 64 MiB of it is seconds of parsing.
constexpr uint64_t kMaxGltfJsonBytes = uint64_t(64) << 20;
// Elements a model's accessors may hold, in all and so also in one (primitives may read one
// accessor many times, so a bound per accessor alone would not bound the model): 2^24 vertices
// are 800 MiB as the chapter's vertices, and a model is held twice during upload. The pixels of
// all its images have a bound too: 1 GiB of RGBA8.
constexpr size_t kMaxElements = size_t(1) << 24;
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

// Reads accessors with every offset checked against its buffer: a file can claim any count.
class Reader {
  public:
    Reader(const std::string& file, const tinygltf::Model& model) : file_(file), m_(model) {}

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw Error("model " + printable(file_, 300) + ": " + where + ": " + what);
    }

    // Element i of accessor `index` as up to 4 floats (normalized integers are scaled to [0, 1]).
    std::vector<glm::vec4> floats(int index, const std::string& where, int minComponents, int maxComponents,
                                  size_t expected = 0) const {
        const auto [acc, data, stride, components, componentSize] = locate(index, where);
        if (expected != 0 && acc->count != expected) // before the allocation a wrong count would cost
            fail(where, std::to_string(acc->count) + " elements for " + std::to_string(expected) + " positions");
        if (components < minComponents || components > maxComponents)
            fail(where, "has " + std::to_string(components) + " components per element, expected " +
                            std::to_string(minComponents) +
                            (minComponents == maxComponents ? "" : " to " + std::to_string(maxComponents)));
        std::vector<glm::vec4> out(acc->count, glm::vec4(0, 0, 0, 1));
        for (size_t i = 0; i < acc->count; ++i)
            for (int c = 0; c < components; ++c)
                out[i][c] = component(data + i * stride + size_t(c) * componentSize, acc);
        return out;
    }

    std::vector<uint32_t> indices(int index, const std::string& where) const {
        const auto [acc, data, stride, components, componentSize] = locate(index, where);
        if (components != 1 || acc->componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
            fail(where, "indices must be scalar unsigned integers");
        std::vector<uint32_t> out(acc->count);
        for (size_t i = 0; i < acc->count; ++i) {
            const uint8_t* p = data + i * stride;
            if (componentSize == 1)
                out[i] = *p;
            else if (componentSize == 2)
                out[i] = uint32_t(p[0]) | uint32_t(p[1]) << 8;
            else
                std::memcpy(&out[i], p, 4);
        }
        return out;
    }

  private:
    struct Located {
        const tinygltf::Accessor* acc;
        const uint8_t* data;
        size_t stride;
        int components;
        size_t componentSize;
    };

    Located locate(int index, const std::string& where) const {
        if (index < 0 || size_t(index) >= m_.accessors.size())
            fail(where, "accessor " + std::to_string(index) + " does not exist");
        const tinygltf::Accessor& acc = m_.accessors[size_t(index)];
        const std::string at = "accessors[" + std::to_string(index) + "]";
        if (acc.sparse.isSparse) fail(at, "sparse accessors are not supported");
        if (acc.bufferView < 0 || size_t(acc.bufferView) >= m_.bufferViews.size()) fail(at, "has no buffer view");
        const tinygltf::BufferView& view = m_.bufferViews[size_t(acc.bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= m_.buffers.size()) fail(at, "its buffer view names no buffer");
        const tinygltf::Buffer& buffer = m_.buffers[size_t(view.buffer)];
        const int components = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
        const int componentSize = tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType));
        if (components <= 0 || componentSize <= 0) fail(at, "has an unknown type or component type");
        const size_t element = size_t(components) * size_t(componentSize);
        const size_t stride = view.byteStride ? view.byteStride : element;
        if (stride < element) fail(at, "its byte stride is smaller than an element");
        // Everything the accessor reads must lie inside the view, and the view inside the buffer.
        // Each test subtracts from a size already known to be larger, so no sum can wrap.
        const uint64_t size = buffer.data.size();
        if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
            fail(at, "its buffer view (offset " + std::to_string(view.byteOffset) + ", length " +
                         std::to_string(view.byteLength) + ") does not fit in a " + std::to_string(size) +
                         "-byte buffer");
        if (acc.count == 0) fail(at, "has no elements");
        if (acc.count > kMaxElements)
            fail(at, std::to_string(acc.count) + " elements; at most " + std::to_string(kMaxElements) + " are read");
        if (acc.count > kMaxElements - read_) // read_ <= kMaxElements always
            fail(at, "the model's accessors hold more than " + std::to_string(kMaxElements) +
                         " elements in all (primitives that read one accessor many times?)");
        read_ += acc.count;
        if (acc.byteOffset > view.byteLength || element > view.byteLength - acc.byteOffset ||
            (acc.count - 1) > (view.byteLength - acc.byteOffset - element) / stride)
            fail(at, std::to_string(acc.count) + " elements from offset " + std::to_string(acc.byteOffset) +
                         " run past the end of its buffer view");
        return {&acc, buffer.data.data() + view.byteOffset + acc.byteOffset, stride, components, size_t(componentSize)};
    }

    static float component(const uint8_t* p, const tinygltf::Accessor* acc) {
        switch (acc->componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return acc->normalized ? p[0] / 255.0f : float(p[0]);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const uint16_t v = uint16_t(p[0] | p[1] << 8);
            return acc->normalized ? v / 65535.0f : float(v);
        }
        default: return 0.0f; // signed integers: not used by the attributes read here
        }
    }

    const std::string& file_;
    const tinygltf::Model& m_;
    mutable size_t read_ = 0; // elements read so far, from all accessors
};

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

//> gltf-checks
// A GLB is a 12-byte header and chunks of (length, type, bytes): the JSON, then the binary buffer.
// Every length is checked against what is left of the file before it is used.
struct GlbChunks {
    std::span<const uint8_t> json, bin;
};
GlbChunks splitGlb(const Reader& r, std::span<const uint8_t> bytes) {
    auto u32 = [&](size_t at) {
        uint32_t v;
        std::memcpy(&v, bytes.data() + at, 4);
        return v;
    };
    if (bytes.size() < 20) r.fail("GLB header", "the file is shorter than a GLB header and its first chunk");
    if (u32(4) != 2)
        r.fail("GLB header", "version " + std::to_string(u32(4)) + "; only glTF 2.0's GLB version 2 is read");
    const uint64_t length = u32(8);
    if (length > bytes.size() || length < 20)
        r.fail("GLB header",
               "it states " + std::to_string(length) + " bytes and the file has " + std::to_string(bytes.size()));
    const uint64_t jsonLength = u32(12);
    if (u32(16) != 0x4E4F534Au) r.fail("GLB header", "the first chunk is not JSON");
    if (jsonLength > length - 20)
        r.fail("GLB JSON chunk", "its " + std::to_string(jsonLength) + " bytes run past the file");
    GlbChunks chunks{bytes.subspan(20, jsonLength), {}};
    const uint64_t next = 20 + jsonLength;
    if (length - next >= 8) {
        const uint64_t binLength = u32(next);
        if (u32(next + 4) == 0x004E4942u) { // "BIN\0"
            if (binLength > length - next - 8)
                r.fail("GLB BIN chunk", "its " + std::to_string(binLength) + " bytes run past the file");
            chunks.bin = bytes.subspan(next + 8, binLength);
        }
    }
    return chunks;
}

// tinygltf forms a pointer into a buffer for each image stored in a buffer view before anything
// checks the view: every view is checked here first, against its buffer's stated byteLength
// (tinygltf then makes each buffer exactly that long, or fails).
void checkBufferViews(const Reader& r, const Json& doc) {
    auto unsignedAt = [&](const Json& o, const char* key, const std::string& at, bool required) -> uint64_t {
        if (!o.is_object() || !o.contains(key)) {
            if (required) r.fail(at, std::string("has no \"") + key + "\"");
            return 0;
        }
        const Json& v = o[key];
        if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
            r.fail(at + "." + key, "must be a whole number of 0 or more");
        return v.get<uint64_t>();
    };
    const Json none = Json::array();
    const Json& buffers =
        doc.is_object() && doc.contains("buffers") && doc["buffers"].is_array() ? doc["buffers"] : none;
    const Json& views =
        doc.is_object() && doc.contains("bufferViews") && doc["bufferViews"].is_array() ? doc["bufferViews"] : none;
    for (size_t i = 0; i < buffers.size(); ++i) // glTF's minimum; tinygltf indexes an empty GLB buffer
        if (unsignedAt(buffers[i], "byteLength", "buffers[" + std::to_string(i) + "]", true) == 0)
            r.fail("buffers[" + std::to_string(i) + "].byteLength", "must be at least 1");
    for (size_t i = 0; i < views.size(); ++i) {
        const std::string at = "bufferViews[" + std::to_string(i) + "]";
        const uint64_t buffer = unsignedAt(views[i], "buffer", at, true);
        if (buffer >= buffers.size()) r.fail(at, "buffer " + std::to_string(buffer) + " does not exist");
        const uint64_t size =
            unsignedAt(buffers[buffer], "byteLength", "buffers[" + std::to_string(buffer) + "]", true);
        const uint64_t offset = unsignedAt(views[i], "byteOffset", at, false);
        const uint64_t length = unsignedAt(views[i], "byteLength", at, true);
        if (offset > size || length > size - offset)
            r.fail(at, "offset " + std::to_string(offset) + " and length " + std::to_string(length) +
                           " do not fit in buffer " + std::to_string(buffer) + "'s " + std::to_string(size) + " bytes");
    }
}

//< gltf-checks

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
    const Reader r(path, g);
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
        r.fail("tinygltf", std::string("the loader failed: ") + e.what());
    }
    auto firstLine = [](std::string s) {
        while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
        const size_t nl = s.find('\n');
        return nl == std::string::npos ? s : s.substr(0, nl); // the JSON was parsed above: no syntax error here
    };
    throwIfStopRequested(); // a stop while tinygltf read a file it names
    if (!ok) throw Error("model " + printable(path, 300) + ": " + (err.empty() ? "cannot parse it" : firstLine(err)));
    Model model;
    if (!warn.empty()) model.notes.push_back(firstLine(warn));

    // What this chapter does not draw is named, never ignored.
    for (const std::string& ext : g.extensionsRequired)
        r.fail("extensionsRequired", "the extension " + ext + " is required and this chapter does not support it");
    if (!g.skins.empty())
        r.fail("skins", "skinned meshes are not supported (" + std::to_string(g.skins.size()) + " skins)");
    for (const std::string& ext : g.extensionsUsed) model.notes.push_back("extension " + ext + " is used and ignored");
    if (!g.animations.empty()) model.notes.push_back(std::to_string(g.animations.size()) + " animation(s) not played");

    for (size_t i = 0; i < g.images.size(); ++i) // tinygltf only warns about an image it could not read
        if (g.images[i].image.empty() || g.images[i].width <= 0 || g.images[i].height <= 0)
            r.fail("images[" + std::to_string(i) + "]" + (g.images[i].uri.empty() ? "" : " " + quote(g.images[i].uri)),
                   "cannot be loaded" + (warn.empty() ? std::string() : ": " + firstLine(warn)));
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
        for (int c = 0; c < 4; ++c) p.baseColour[c] = float(pbr.baseColorFactor[size_t(c)]);
        p.metallic = float(pbr.metallicFactor);
        p.roughness = float(pbr.roughnessFactor);
        for (int c = 0; c < 3 && m.emissiveFactor.size() == 3; ++c) p.emissive[c] = float(m.emissiveFactor[size_t(c)]);
        if (!finite(p.baseColour) || !finite(glm::vec4(p.emissive, p.metallic + p.roughness)))
            r.fail(at, "a factor is not a finite number");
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
    if (model.instances.empty()) throw Error("model " + path + ": no node of its scene has a mesh");
    return model;
}
//< load-gltf

} // namespace vkt
