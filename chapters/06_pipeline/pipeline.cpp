#include "pipeline.hpp"

#include "check.hpp"
#include "device.hpp"
#include "pass_target.hpp"

namespace vkt {

Pipeline createGraphicsPipeline(VkDevice device, VkPipelineCache cache, const GraphicsPipelineDesc& d) {
    // What the shaders read and write against this description (support: common/spirv_file.hpp).
    checkShaderInterface(d.vertexCode, d.attributes, d.fragmentCode);
    //> pipeline-stages
    const VkPipelineShaderStageCreateInfo stages[] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = d.vertex,
         .pName = "main"},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
         .module = d.fragment,
         .pName = "main",
         .pSpecializationInfo = d.fragmentConstants},
    };
    //< pipeline-stages
    //> pipeline-input
    const VkPipelineVertexInputStateCreateInfo vertexInput{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
        .vertexBindingDescriptionCount = static_cast<uint32_t>(d.bindings.size()),
        .pVertexBindingDescriptions = d.bindings.data(),
        .vertexAttributeDescriptionCount = static_cast<uint32_t>(d.attributes.size()),
        .pVertexAttributeDescriptions = d.attributes.data(),
    };
    const VkPipelineInputAssemblyStateCreateInfo inputAssembly{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO, .topology = d.topology};
    //< pipeline-input
    //> pipeline-raster
    // Viewport and scissor are dynamic: a resized window needs no new pipeline.
    const VkPipelineViewportStateCreateInfo viewport{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO, .viewportCount = 1, .scissorCount = 1};
    const VkPipelineRasterizationStateCreateInfo raster{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = d.polygonMode,
        .cullMode = d.cullMode,
        .frontFace = d.frontFace,
        .lineWidth = 1.0f,
    };
    //< pipeline-raster
    //> pipeline-multisample
    // Sample shading runs the fragment shader for (at least) minSampleShading of the samples
    // instead of once per pixel (it needs the sampleRateShading feature). Only inputs decorated
    // Sample are certain to be interpolated at each sample's position: for the others the
    // specification lets every sample of a pixel get one value, and lavapipe does just that.
    const VkPipelineMultisampleStateCreateInfo multisample{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = d.samples,
        .sampleShadingEnable = d.minSampleShading > 0.0f ? VK_TRUE : VK_FALSE,
        .minSampleShading = d.minSampleShading};
    //< pipeline-multisample
    //> pipeline-blend
    const VkPipelineColorBlendStateCreateInfo blend{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                                    .attachmentCount = 1,
                                                    .pAttachments = &d.colourBlend};
    const VkDynamicState dynamics[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    const VkPipelineDynamicStateCreateInfo dynamic{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                                   .dynamicStateCount = 2,
                                                   .pDynamicStates = dynamics};
    //< pipeline-blend
    //> pipeline-rendering
    // Without a render pass (dynamic rendering), the pipeline names the formats it renders into.
    const RenderPassDesc* r = d.renderPass == VK_NULL_HANDLE ? d.rendering : nullptr;
    const VkFormat colourFormat = r ? r->attachments[r->colour.attachment].format : VK_FORMAT_UNDEFINED;
    const VkFormat depthFormat = r && r->depth ? r->attachments[r->depth->attachment].format : VK_FORMAT_UNDEFINED;
    const bool stencil = hasStencil(depthFormat);
    const VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                                  .colorAttachmentCount = 1,
                                                  .pColorAttachmentFormats = &colourFormat,
                                                  .depthAttachmentFormat = depthFormat,
                                                  .stencilAttachmentFormat =
                                                      stencil ? depthFormat : VK_FORMAT_UNDEFINED};
    //< pipeline-rendering
    //> pipeline-info
    const VkGraphicsPipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
        .pNext = r ? &rendering : nullptr,
        .stageCount = 2,
        .pStages = stages,
        .pVertexInputState = &vertexInput,
        .pInputAssemblyState = &inputAssembly,
        .pViewportState = &viewport,
        .pRasterizationState = &raster,
        .pMultisampleState = &multisample,
        .pDepthStencilState = d.depthStencil ? &*d.depthStencil : nullptr,
        .pColorBlendState = &blend,
        .pDynamicState = &dynamic,
        .layout = d.layout,
        .renderPass = d.renderPass,
        .subpass = 0,
    };
    Pipeline pipeline(device);
    VK_CHECK(vkCreateGraphicsPipelines(device, cache, 1, &info, nullptr, &pipeline.handle));
    //< pipeline-info
    return pipeline;
}

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent) {
    // Depth range 0..1: the full range of Vulkan's depth. The viewport maps NDC to pixels.
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

} // namespace vkt
