#include "scene.hpp"
#include "scene_json.hpp"

#include "app.hpp"
#include "error.hpp"
#include "texture.hpp"
#include "untrusted.hpp"

#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

namespace vkt {

namespace {

constexpr uint64_t kMaxSceneBytes = uint64_t(64) << 20;
constexpr double kDegrees = 3.14159265358979323846 / 180.0;

// Loads the image files that materials name, once each.
class ImageFiles {
  public:
    ImageFiles(Scene& scene, std::string folder) : scene_(scene), folder_(std::move(folder)) {}
    int get(Field&& field) {
        const std::string name = field.string();
        const std::string path = (std::filesystem::path(folder_) / name).lexically_normal().string();
        if (const auto it = index_.find(path); it != index_.end()) return it->second;
        try {
            scene_.images.push_back({path, loadImageFile(path)});
        } catch (const Error& e) {
            field.fail(e.what());
        }
        return index_[path] = int(scene_.images.size() - 1);
    }

  private:
    Scene& scene_;
    std::string folder_;
    std::map<std::string, int> index_;
};

PbrMaterial parseMaterial(Field f, const std::string& name, ImageFiles& images) {
    f.expect(Json::value_t::object, "an object");
    PbrMaterial m;
    m.name = name;
    //> parse-material
    m.baseColour =
        glm::vec4(f.vec3("baseColor", glm::vec3(1.0f), kFractionRange), f.number("alpha", 1.0, kFractionRange));
    m.metallic = float(f.number("metallic", 0.0, kFractionRange)); // the ranges: geometry.hpp
    m.roughness = float(f.number("roughness", 0.5, kFractionRange));
    m.emissive = f.vec3("emissive", glm::vec3(0.0f), kEmissiveRange);
    m.normalScale = float(f.number("normalScale", 1.0, kNormalScaleRange));
    m.occlusionStrength = float(f.number("occlusionStrength", 1.0, kFractionRange));
    //< parse-material
    const std::string mode = f.string("alphaMode", "opaque");
    if (mode == "opaque")
        m.alphaMode = AlphaMode::Opaque;
    else if (mode == "mask")
        m.alphaMode = AlphaMode::Mask;
    else if (mode == "blend")
        m.alphaMode = AlphaMode::Blend;
    else
        f.at("alphaMode").fail("expected opaque, mask or blend, got " + quote(mode));
    m.alphaCutoff = float(f.number("alphaCutoff", 0.5, kFractionRange));
    m.doubleSided = f.has("doubleSided") && f.at("doubleSided").boolean();
    if (f.has("baseColorTexture")) m.textures.baseColour = images.get(f.at("baseColorTexture"));
    if (f.has("metallicRoughnessTexture")) m.textures.metallicRoughness = images.get(f.at("metallicRoughnessTexture"));
    if (f.has("normalTexture")) m.textures.normal = images.get(f.at("normalTexture"));
    if (f.has("occlusionTexture")) m.textures.occlusion = images.get(f.at("occlusionTexture"));
    if (f.has("emissiveTexture")) m.textures.emissive = images.get(f.at("emissiveTexture"));
    f.checkKeys();
    return m;
}

glm::mat4 parseTransform(Field& f) {
    const glm::vec3 position = f.vec3("position", glm::vec3(0.0f), -1e6, 1e6);
    const glm::vec3 rotation = f.vec3("rotation", glm::vec3(0.0f), -3600.0, 3600.0); // degrees about X, Y, Z
    glm::vec3 scale(1.0f);
    if (f.has("scale")) {
        Field s = f.at("scale");
        scale = s.json().is_array() ? s.vec3(1e-6, 1e6) : glm::vec3(float(s.number(1e-6, 1e6)));
    }
    glm::mat4 m = glm::translate(glm::mat4(1.0f), position);
    m = glm::rotate(m, float(double(rotation.z) * kDegrees), glm::vec3(0, 0, 1));
    m = glm::rotate(m, float(double(rotation.y) * kDegrees), glm::vec3(0, 1, 0));
    m = glm::rotate(m, float(double(rotation.x) * kDegrees), glm::vec3(1, 0, 0));
    return glm::scale(m, scale);
}

glm::vec3 unitDirection(Field f) {
    const glm::vec3 d = f.vec3(-1e6, 1e6);
    if (!(glm::length(d) > 1e-6f)) f.fail("a direction must not be zero");
    return glm::normalize(d);
}

Light parseLight(Field f) {
    f.expect(Json::value_t::object, "an object");
    Light l;
    const std::string type = f.has("type") ? f.at("type").string() : "";
    if (type == "point")
        l.type = LightType::Point;
    else if (type == "spot")
        l.type = LightType::Spot;
    else if (type == "directional")
        l.type = LightType::Directional;
    else if (f.has("type"))
        f.at("type").fail("expected point, spot or directional, got " + quote(type));
    else
        f.fail("a light needs a \"type\": point, spot or directional");
    if (l.type != LightType::Directional) l.position = f.vec3("position", l.position, -1e6, 1e6);
    if (l.type != LightType::Point) {
        if (!f.has("direction")) f.fail("a " + type + " light needs a \"direction\"");
        l.direction = unitDirection(f.at("direction"));
    }
    l.colour = f.vec3("colour", l.colour, 0.0, 1.0);
    l.intensity = float(f.number("intensity", 1.0, 0.0, 1e9));
    if (l.type == LightType::Spot) {
        l.outerAngle = float(f.number("outerAngle", 45.0, 0.01, 90.0) * kDegrees);
        l.innerAngle = float(f.number("innerAngle", 0.0, 0.0, 90.0) * kDegrees);
        if (l.innerAngle >= l.outerAngle) f.at("innerAngle").fail("must be smaller than outerAngle");
    }
    f.checkKeys();
    return l;
}

void addModel(Scene& scene, Field& f, const std::string& file, int material, const glm::mat4& transform,
              const std::string& name) {
    Model model;
    try {
        model = loadModel(file);
    } catch (const Error& e) {
        f.at("model").fail(e.what());
    }
    const int meshBase = int(scene.meshes.size()), materialBase = int(scene.materials.size());
    const int imageBase = int(scene.images.size());
    for (ModelImage& image : model.images) scene.images.push_back(std::move(image));
    for (PbrMaterial m : model.materials) {
        for (int* t : {&m.textures.baseColour, &m.textures.metallicRoughness, &m.textures.normal, &m.textures.occlusion,
                       &m.textures.emissive})
            if (*t >= 0) *t += imageBase;
        scene.materials.push_back(m);
    }
    for (PbrMesh& mesh : model.meshes) {
        for (PbrSubmesh& s : mesh.submeshes)
            if (s.material >= 0) s.material += materialBase;
        scene.meshes.push_back(std::move(mesh));
    }
    for (const ModelInstance& i : model.instances)
        scene.objects.push_back({name, meshBase + i.mesh, material, transform * i.transform});
}

Scene parseScene(const std::string& path, const Json& root, const SceneExtension* extension) {
    Scene scene;
    scene.file = path;
    Field top(path, root, "");
    top.expect(Json::value_t::object, "an object at the top level");
    const std::string folder = std::filesystem::path(path).parent_path().string();
    ImageFiles images(scene, folder);

    if (top.has("camera")) {
        Field c = top.at("camera");
        c.expect(Json::value_t::object, "an object");
        scene.camera.position = c.vec3("position", scene.camera.position, -1e6, 1e6);
        scene.camera.target = c.vec3("target", scene.camera.target, -1e6, 1e6);
        scene.camera.up = c.vec3("up", scene.camera.up, -1.0, 1.0);
        scene.camera.fovY = float(c.number("fov", 45.0, 1.0, 170.0) * kDegrees);
        scene.camera.nearPlane = float(c.number("near", 0.05, 1e-6, 1e6));
        scene.camera.farPlane = float(c.number("far", 100.0, 1e-6, 1e9));
        if (scene.camera.farPlane <= scene.camera.nearPlane) c.at("far").fail("must be greater than near");
        const glm::vec3 forward = scene.camera.target - scene.camera.position;
        if (!(glm::length(forward) > 1e-6f)) c.fail("position and target are the same point");
        if (!(glm::length(glm::cross(forward, scene.camera.up)) > 1e-6f * glm::length(forward)))
            c.fail("up is zero or parallel to the view direction");
        c.checkKeys();
    }
    scene.exposure = float(top.number("exposure", 1.0, 1e-6, 1e6));
    if (top.has("tonemap")) {
        Field t = top.at("tonemap");
        try {
            scene.toneMap = parseToneMap(t.string());
        } catch (const UsageError& e) {
            t.fail(e.what());
        }
    }
    scene.ambient = top.vec3("ambient", scene.ambient, 0.0, 1e6);
    if (top.has("environment")) {
        Field e = top.at("environment");
        e.expect(Json::value_t::object, "an object");
        Environment env;
        env.colour = e.vec3("colour", env.colour, 0.0, 1e6);
        if (e.has("image")) {
            env.image = (std::filesystem::path(folder) / e.at("image").string()).lexically_normal().string();
            if (const std::string problem = fileProblem(env.image); !problem.empty())
                e.at("image").fail(printable(env.image, 300) + ": " + problem);
        }
        env.intensity = float(e.number("intensity", 1.0, 0.0, 1e6));
        e.checkKeys();
        scene.environment = env;
    }
    scene.environmentBackground = scene.environment.has_value();
    if (top.has("background")) {
        Field b = top.at("background");
        if (b.json().is_array()) {
            scene.environmentBackground = false;
            scene.backgroundColour = b.vec3(0.0, 1e6);
        } else if (const std::string kind = b.string(); kind == "color") {
            scene.environmentBackground = false;
        } else if (kind == "environment") {
            if (!scene.environment) b.fail("\"environment\" needs the scene's \"environment\", and it has none");
            scene.environmentBackground = true;
        } else {
            b.fail("expected \"environment\", \"color\" or [r, g, b], got " + quote(kind, 40));
        }
    }

    std::map<std::string, int> named;
    if (top.has("materials")) {
        Field ms = top.at("materials");
        ms.expect(Json::value_t::object, "an object of named materials");
        for (const auto& [name, value] : ms.json().items()) {
            named[name] = int(scene.materials.size());
            scene.materials.push_back(parseMaterial(Field(path, value, ms.path() + "." + name), name, images));
        }
    }

    if (!top.has("objects")) top.fail("the scene has no \"objects\"");
    Field objects = top.at("objects");
    objects.expect(Json::value_t::array, "an array");
    std::map<std::string, int> shapes;
    if (objects.size() > kMaxObjects)
        objects.fail(std::to_string(objects.size()) + " objects; at most " + std::to_string(kMaxObjects) +
                     " are drawn");
    for (size_t i = 0; i < objects.size(); ++i) {
        if (i % 256 == 0) throwIfStopRequested();
        Field o = objects.item(i);
        o.expect(Json::value_t::object, "an object");
        const std::string name = o.string("name", o.path());
        int material = -1;
        if (o.has("material")) {
            Field m = o.at("material");
            if (m.json().is_string()) {
                const auto it = named.find(m.string());
                if (it == named.end()) m.fail("unknown material " + quote(m.string()));
                material = it->second;
            } else {
                material = int(scene.materials.size());
                scene.materials.push_back(parseMaterial(m, name, images));
            }
        }
        const glm::mat4 transform = parseTransform(o);
        const bool shape = o.has("shape"), model = o.has("model");
        if (shape == model) o.fail("an object needs exactly one of \"shape\" or \"model\"");
        if (shape) {
            const std::string kind = o.at("shape").string();
            if (!shapes.count(kind)) {
                if (kind == "sphere")
                    scene.meshes.push_back(makeSphere());
                else if (kind == "plane")
                    scene.meshes.push_back(makePlane());
                else if (kind == "cube")
                    scene.meshes.push_back(makeCube());
                else
                    o.at("shape").fail("unknown shape " + quote(kind) + " (sphere, plane or cube)");
                shapes[kind] = int(scene.meshes.size() - 1);
            }
            if (material < 0) { // a shape without a material gets the default one
                material = int(scene.materials.size());
                scene.materials.push_back(PbrMaterial{.name = name});
            }
            scene.objects.push_back({name, shapes[kind], material, transform});
        } else {
            const std::string file =
                (std::filesystem::path(folder) / o.at("model").string()).lexically_normal().string();
            addModel(scene, o, file, material, transform, name);
            if (scene.objects.size() > kMaxObjects)
                o.at("model").fail("the scene now has " + std::to_string(scene.objects.size()) +
                                   " objects, counting the model's mesh instances; at most " +
                                   std::to_string(kMaxObjects) + " are drawn");
        }
        o.checkKeys();
    }

    if (top.has("lights")) {
        Field ls = top.at("lights");
        ls.expect(Json::value_t::array, "an array");
        if (ls.size() > kMaxLights)
            ls.fail(std::to_string(ls.size()) + " lights; at most " + std::to_string(kMaxLights) + " are supported");
        for (size_t i = 0; i < ls.size(); ++i) {
            scene.lights.push_back(parseLight(ls.item(i)));
            scene.lights.back().index = uint32_t(i);
        }
    }
    //> scene-extension
    // A later chapter's part of the scene (chapter 11's particles) is read by that chapter, with
    // the same field checks; without a reader its key is unknown like any other.
    if (extension && top.has(extension->key.c_str())) {
        Field part = top.at(extension->key.c_str());
        extension->read(part);
    }
    //< scene-extension
    top.checkKeys();
    return scene;
}

} // namespace

Scene loadScene(const std::string& path, const SceneExtension* extension) {
    const Json root = parseJson("scene", path, readFileBytes(path, "scene", kMaxSceneBytes));
    try {
        return parseScene(path, root, extension);
    } catch (const Json::exception& e) { // a type the checks above let through
        throw Error("scene " + printable(path, 300) + ": " + printable(e.what(), 300));
    }
}

ToneMap parseToneMap(const std::string& name) {
    if (name == "none") return ToneMap::None;
    if (name == "reinhard") return ToneMap::Reinhard;
    if (name == "aces") return ToneMap::Aces;
    if (name == "neutral") return ToneMap::Neutral;
    if (name == "aces-fitted") return ToneMap::AcesFitted;
    if (name == "aces-reference") return ToneMap::AcesReference;
    throw UsageError("unknown tone map " + quote(name) +
                     " (none, reinhard, aces, aces-fitted, aces-reference or neutral)");
}

const char* toneMapName(ToneMap t) {
    switch (t) {
    case ToneMap::None: return "none";
    case ToneMap::Reinhard: return "reinhard";
    case ToneMap::Aces: return "aces";
    case ToneMap::Neutral: return "neutral";
    case ToneMap::AcesFitted: return "aces-fitted";
    case ToneMap::AcesReference: return "aces-reference";
    }
    return "?";
}

} // namespace vkt
