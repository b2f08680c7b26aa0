// SPIR-V files read and checked before any driver sees them, and where the build put them.
//
// Support, not a Vulkan lesson: chapter 05 and every later chapter load their shaders in one call.
//
// support: safe to skip on a first read.
#pragma once

#include "options.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace vkt {

//> spirv-shader
// A SPIR-V file, checked before any driver sees it, and the interface it declares.
struct SpirvShader {
    std::string path;
    VkShaderStageFlagBits stage{};
    std::vector<uint32_t> words;
    std::vector<uint32_t> inputLocations;  // Location of each user-defined Input variable
    std::vector<uint32_t> outputLocations; // ... and of each Output variable
};

// Reads a SPIR-V file and checks it: it exists, is not empty, its size is a multiple of 4, it
// starts with the SPIR-V magic number and a version up to 1.6, no instruction runs past the end,
// SPIRV-Tools' validator accepts it for Vulkan 1.3, and it has an entry point named "main" for
// `stage`. Each failure is a vkt::Error naming the file and the problem.
SpirvShader loadSpirv(const std::string& path, VkShaderStageFlagBits stage);
// The same checks of SPIR-V already in memory (a module a program transformed), named `path`.
SpirvShader checkSpirv(const std::string& path, VkShaderStageFlagBits stage, std::vector<uint32_t> words);
//< spirv-shader

// The shaders' interface against a graphics pipeline, before the driver sees it: every location
// the vertex shader reads must be fed by one of `attributes`, and the fragment shader may write
// only the one colour attachment (location 0). A mismatch is undefined behaviour that some drivers
// turn into a crash. Either shader may be null (not checked); a vkt::Error names the file.
void checkShaderInterface(const SpirvShader* vertex, const std::vector<VkVertexInputAttributeDescription>& attributes,
                          const SpirvShader* fragment);

// The flag of every chapter that loads shaders; shaderDirectory() reads it.
inline const ExtraFlag kShaderDirFlag{"--shader-dir", "DIR",
                                      "where to find the compiled .spv files (default: the build's shaders/)"};

// Where the build put the compiled shaders: --shader-dir when given, else <exe>/../shaders.
std::string shaderDirectory(const Options& options);

} // namespace vkt
