// Chapter 09: Wavefront OBJ models loaded with tinyobjloader.
#pragma once

#include "buffers.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace vkt {

struct Material {
    std::string name;
    glm::vec3 diffuse{1.0f};    // Kd
    std::string diffuseTexture; // map_Kd, resolved against the .mtl's folder; empty when none
    // The MTL PBR extension, for chapter 10 (tinyobjloader's defaults when the file has none).
    float roughness = 0.0f;                        // Pr (0 when the file has none: chapter 10 then derives it from Ns)
    float shininess = 0.0f;                        // Ns
    float metallic = 0.0f;                         // Pm
    glm::vec3 emission{0.0f};                      // Ke
    std::string normalTexture;                     // norm (or bump)
    std::string roughnessTexture, metallicTexture; // map_Pr, map_Pm
};

// The triangles of one material, a range of the index buffer.
struct Submesh {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    int material = -1; // index into Mesh::materials; -1: no material (white)
};

struct Mesh {
    std::vector<Vertex> vertices; // unique: shared corners are stored once
    std::vector<uint32_t> indices;
    std::vector<Submesh> submeshes;
    std::vector<Material> materials;
    size_t groups = 0;            // the file's o/g groups (tinyobjloader's shapes)
    size_t faceCorners = 0;       // triangles x 3, before deduplication
    bool normalsComputed = false; // the file had no normals: area-weighted face normals were used
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
};

// Loads positions, normals, UVs and vertex colours, triangulating polygons, merging identical
// corners by hashing, computing normals when the file has none, and grouping triangles by
// material. vkt::Error naming the file and the problem when it is missing, unreadable, refers
// to vertices it does not have, or has no faces.
Mesh loadObj(const std::string& path);

} // namespace vkt
