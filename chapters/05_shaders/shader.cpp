#include "shader.hpp"

#include "check.hpp"

namespace vkt {

ShaderModule createShaderModule(VkDevice device, const SpirvShader& shader) {
    const VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                        .codeSize = shader.words.size() * 4,
                                        .pCode = shader.words.data()};
    ShaderModule module(device);
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module.handle));
    return module;
}

//> compute-pipeline
PipelineLayout createPipelineLayout(VkDevice device, const std::vector<VkDescriptorSetLayout>& setLayouts,
                                    const std::vector<VkPushConstantRange>& pushRanges) {
    const VkPipelineLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                          .setLayoutCount = static_cast<uint32_t>(setLayouts.size()),
                                          .pSetLayouts = setLayouts.data(),
                                          .pushConstantRangeCount = static_cast<uint32_t>(pushRanges.size()),
                                          .pPushConstantRanges = pushRanges.data()};
    PipelineLayout layout(device);
    VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout.handle));
    return layout;
}
Pipeline createComputePipeline(VkDevice device, const ShaderModule& module, VkPipelineLayout layout,
                               const Specialization* constants) {
    const VkComputePipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
                                           .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                                                     .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                                                     .module = module,
                                                     .pName = "main",
                                                     .pSpecializationInfo = constants ? constants->info() : nullptr},
                                           .layout = layout};
    Pipeline pipeline(device); // created empty, filled by the create call
    VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline.handle));
    return pipeline;
}
//< compute-pipeline

} // namespace vkt
