// Chapter 10: the meshes of a scene. The vertex gains a tangent (for normal maps), the built-in
// sphere, plane and cube are generated here, and models come from OBJ (chapter 09's loader) or
// glTF 2.0 (tinygltf).
#pragma once

#include "image_io.hpp"
#include "untrusted.hpp"

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vkt {

//> pbr-vertex
// Chapter 09's vertex without the colour, with a tangent: xyz along increasing u on the surface,
// w = +1 or -1 saying whether the bitangent is cross(N, T) or its opposite (mirrored UVs).
struct PbrVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec4 tangent;

    static VkVertexInputBindingDescription binding() { return {0, sizeof(PbrVertex), VK_VERTEX_INPUT_RATE_VERTEX}; }
    static std::array<VkVertexInputAttributeDescription, 4> attributes() {
        return {{{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(PbrVertex, position)},
                 {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(PbrVertex, normal)},
                 {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(PbrVertex, uv)},
                 {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(PbrVertex, tangent)}}};
    }
};
//< pbr-vertex
static_assert(sizeof(PbrVertex) == 48);

enum class AlphaMode { Opaque, Mask, Blend };

// A texture a material reads: an index into Scene::images, or -1 (none).
struct MaterialTextures {
    int baseColour = -1, metallicRoughness = -1, normal = -1, occlusion = -1, emissive = -1;
};

//> material
// glTF's metallic-roughness material. Each factor multiplies its texture when there is one.
struct PbrMaterial {
    std::string name;
    glm::vec4 baseColour{1.0f}; // linear RGB and alpha
    float metallic = 0.0f;
    float roughness = 0.5f; // perceptual: alpha = roughness^2
    glm::vec3 emissive{0.0f};
    float normalScale = 1.0f;
    float occlusionStrength = 1.0f;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    MaterialTextures textures;
};
//< material

//> material-ranges
// The range of each material value, whatever its source (a scene's material, an .mtl record, a
// glTF material): a value outside it is an error that names it, never clamped or taken as it is.
// Colours and factors are fractions; emission is radiance, bounded so that it stays finite through
// the exposure; a normal map scaled past 10 describes no surface.
inline constexpr ValueRange kFractionRange{0.0, 1.0}; // colour, alpha, metallic, roughness, occlusion, cutoff
inline constexpr ValueRange kEmissiveRange{0.0, 1e6};
inline constexpr ValueRange kNormalScaleRange{-10.0, 10.0};
inline constexpr ValueRange kShininessRange{0.0, 1e6}; // MTL's Ns, a Phong exponent
// The first value of `m` outside its range, named as PbrMaterial names it, or "": the rule that
// every material meets before it is drawn, checked once a scene is loaded.
std::string materialProblem(const PbrMaterial& m);
//< material-ranges

struct PbrSubmesh {
    uint32_t firstIndex = 0, indexCount = 0;
    int material = -1; // into Scene::materials; -1: the object's material
};

struct PbrMesh {
    std::string name;
    std::vector<PbrVertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<PbrSubmesh> submeshes;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
    bool tangentsComputed = false;
};

// The built-in shapes, each with unit size: a sphere of radius 1 (`segments` around, half as many
// from pole to pole), a 2x2 plane in XZ facing +Y, and a cube from -1 to 1.
PbrMesh makeSphere(uint32_t segments = 64);
PbrMesh makePlane();
PbrMesh makeCube();

// Per-vertex tangents from the UV mapping (summed over the triangles at the vertex, made
// perpendicular to its normal, with the handedness of the mapping). A triangle with collapsed UVs
// adds nothing; a vertex left without a tangent gets any unit vector perpendicular to its normal.
void computeTangents(PbrMesh& mesh);
void computeBounds(PbrMesh& mesh);

// What a model file adds to a scene: meshes, their materials and images, and where the file's own
// hierarchy places each mesh (glTF nodes; OBJ: one mesh at the origin).
struct ModelImage {
    std::string name; // the file, or "<model>: image N" for one inside a glTF buffer
    Image8 pixels;
};
struct ModelInstance {
    int mesh = 0;
    glm::mat4 transform{1.0f};
};
struct Model {
    std::vector<PbrMesh> meshes;
    std::vector<PbrMaterial> materials; // submesh material indices refer to these
    std::vector<ModelImage> images;     // material texture indices refer to these
    std::vector<ModelInstance> instances;
    std::vector<std::string> notes; // what was approximated, for the log
};

// By extension: .obj (chapter 09's loader, with the MTL PBR extension Pr/Pm/Ke/norm), .gltf or
// .glb. vkt::Error naming the file and the problem (a missing buffer, an index out of range, a
// feature the chapter does not draw: skins, morph targets, a required extension). Its notes are
// printed as warnings naming the file.
Model loadModel(const std::string& path);
Model loadGltf(const std::string& path);
Model loadObjModel(const std::string& path);

} // namespace vkt
