// Chapter 05: shader modules, specialization constants and compute pipelines, made from SPIR-V
// that common/spirv_file.* has read and checked.
#pragma once

#include "owner.hpp"
#include "spirv_file.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace vkt {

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

//> pipeline-layout
// What a pipeline's shaders may access: descriptor set layouts and push-constant ranges.
PipelineLayout createPipelineLayout(VkDevice device, const std::vector<VkDescriptorSetLayout>& setLayouts = {},
                                    const std::vector<VkPushConstantRange>& pushRanges = {});
//< pipeline-layout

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
