// Chapter 05: what a compute or graphics pipeline may access. A descriptor set layout lists the
// resources a shader reads (bindings), and a pool holds the sets that point at them; a pipeline
// layout (shader.hpp) joins set layouts and push-constant ranges. Chapter 05 binds one storage
// image with them.
#pragma once

#include "shader.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace vkt {

//> descriptor-helpers
// Descriptor plumbing: a set layout from bindings, and a pool sized for `sets` copies of it.
DescriptorSetLayout createSetLayout(VkDevice device, const std::vector<VkDescriptorSetLayoutBinding>& bindings);
DescriptorPool createPoolFor(VkDevice device, const std::vector<VkDescriptorSetLayoutBinding>& bindings, uint32_t sets);
std::vector<VkDescriptorSet> allocateSets(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout,
                                          uint32_t count);
//< descriptor-helpers

} // namespace vkt
