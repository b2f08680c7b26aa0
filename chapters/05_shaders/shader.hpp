// Chapter 05: SPIR-V loaded and checked, shader modules, specialization constants.
#pragma once

#include "options.hpp"
#include "owner.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <cstring>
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

// The flag of every chapter that loads shaders; shaderDirectory() reads it.
inline const ExtraFlag kShaderDirFlag{"--shader-dir", "DIR",
                                      "where to find the compiled .spv files (default: the build's shaders/)"};

// Where the build put the compiled shaders: --shader-dir when given, else <exe>/../shaders.
std::string shaderDirectory(const Options& options);

//> owners
// The objects a pipeline is made of, first created in this chapter (its compute pipeline) and
// used by every later one.
using ShaderModule = DeviceObject<VkShaderModule, vkDestroyShaderModule>;
using DescriptorSetLayout = DeviceObject<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DescriptorPool = DeviceObject<VkDescriptorPool, vkDestroyDescriptorPool>; // frees its sets too
using PipelineLayout = DeviceObject<VkPipelineLayout, vkDestroyPipelineLayout>;
using Pipeline = DeviceObject<VkPipeline, vkDestroyPipeline>;
//< owners

ShaderModule createShaderModule(VkDevice device, const SpirvShader& shader);

// A compute pipeline of `module`'s "main" with `layout` and optional specialization constants.
class Specialization;
Pipeline createComputePipeline(VkDevice device, const ShaderModule& module, VkPipelineLayout layout,
                               const Specialization* constants = nullptr);

//> specialization
// Specialization constants: values fixed when the pipeline is created, so the compiler folds them
// like literals. Each entry maps a constant_id to bytes in one data block.
class Specialization {
  public:
    template <typename T> Specialization& set(uint32_t constantId, T value) {
        static_assert(sizeof(T) == 4, "GLSL int, uint, float and bool constants are 4 bytes");
        entries_.push_back({constantId, static_cast<uint32_t>(data_.size()), sizeof(T)});
        data_.resize(data_.size() + sizeof(T));
        std::memcpy(data_.data() + entries_.back().offset, &value, sizeof(T));
        info_ = {static_cast<uint32_t>(entries_.size()), entries_.data(), data_.size(), data_.data()};
        return *this;
    }
    const VkSpecializationInfo* info() const { return entries_.empty() ? nullptr : &info_; }

  private:
    std::vector<VkSpecializationMapEntry> entries_;
    std::vector<uint8_t> data_;
    VkSpecializationInfo info_{};
};
//< specialization

} // namespace vkt
