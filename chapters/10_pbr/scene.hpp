// Chapter 10: a scene in JSON. Camera, materials, objects (built-in shapes and model files),
// lights, ambient light or an environment, exposure and tone mapping. Everything is read and
// checked before any Vulkan object exists, so that a bad scene is one clear error.
#pragma once

#include "geometry.hpp"

#include <glm/glm.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vkt {

enum class LightType { Point = 0, Spot = 1, Directional = 2 };

//> scene
struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f}; // where the light travels (unit)
    glm::vec3 colour{1.0f};
    float intensity = 1.0f;    // point, spot: radiant intensity (W/sr); directional: irradiance (W/m^2)
    float innerAngle = 0.0f;   // spot: radians from the axis, full strength inside
    float outerAngle = 0.785f; // spot: nothing outside
    uint32_t index = 0;        // its place in the scene file's "lights", kept when --max-lights drops others
};

struct Camera {
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovY = 0.7853982f; // radians, vertical
    float nearPlane = 0.05f, farPlane = 100.0f;
};

struct Environment {
    glm::vec3 colour{1.0f}; // a constant environment ...
    std::string image;      // ... or an equirectangular Radiance .hdr file
    float intensity = 1.0f; // multiplies either
};

enum class ToneMap { None = 0, Reinhard = 1, Aces = 2, Neutral = 3, AcesFitted = 4, AcesReference = 5 };

struct SceneObject {
    std::string name;
    int mesh = 0;      // into Scene::meshes
    int material = -1; // into Scene::materials, for every submesh; -1: the submeshes' own
    glm::mat4 transform{1.0f};
};

struct Scene {
    std::string file;
    Camera camera;
    std::vector<PbrMesh> meshes;
    std::vector<PbrMaterial> materials;
    std::vector<ModelImage> images;
    std::vector<SceneObject> objects;
    std::vector<Light> lights;
    glm::vec3 ambient{0.0f};
    std::optional<Environment> environment;
    // What the camera sees where no object is: the environment itself (drawn in the HDR pass at
    // the far plane, exposed and tone-mapped with the scene), or a constant linear radiance.
    // "background": "environment" | "color" | [r, g, b]; "environment" is the default when the
    // scene has one, and "color" (black) otherwise.
    bool environmentBackground = false;
    glm::vec3 backgroundColour{0.0f};
    float exposure = 1.0f;
    ToneMap toneMap = ToneMap::Aces;
};
//< scene

inline constexpr size_t kMaxLights = 1024;
// Objects in a scene, counting every mesh instance a glTF's nodes place: each is drawn every frame,
// one draw per part, and past about 10^5 draws a frame is spent recording them (and on lavapipe,
// seconds). The same bound limits how many nodes a glTF's hierarchy may visit, since nodes that
// name their children twice expand exponentially.
inline constexpr size_t kMaxObjects = size_t(1) << 17;

// The material a submesh of an object is drawn with: the object's, else the submesh's own; -1 when
// neither has one (glTF's default material applies).
inline int materialIndex(const SceneObject& object, const PbrSubmesh& part) {
    return object.material >= 0 ? object.material : part.material;
}

class Field;
// A part of the scene file that a later chapter reads itself (chapter 11: "particles").
struct SceneExtension {
    std::string key;
    std::function<void(Field&)> read;
};

// Reads and checks a scene. vkt::Error "scene FILE: JSON.PATH: problem" for a bad field; a key the
// format does not have is a warning on stdout. Paths inside are relative to the scene's folder.
Scene loadScene(const std::string& path, const SceneExtension* extension = nullptr);

// The default scene's camera, lights and environment around `modelPath` alone, the camera framing
// its bounds (--model).
Scene modelScene(const std::string& defaultScene, const std::string& modelPath);

ToneMap parseToneMap(const std::string& name); // none, reinhard, aces, aces-fitted, aces-reference, neutral
const char* toneMapName(ToneMap t);

} // namespace vkt
