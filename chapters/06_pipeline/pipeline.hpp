// Chapter 06: the graphics pipeline, with one description for the giant create-info.
#pragma once

#include "render_pass.hpp"
#include "shader.hpp"

#include <vulkan/vulkan.h>

#include <optional>
#include <string>
#include <vector>

namespace vkt {

class Device;

//> builder
// The colour attachment written as the fragment shader outputs it, no blending: this chapter's
// pipelines. A chapter that blends fills in its own state.
inline constexpr VkPipelineColorBlendAttachmentState kNoBlending{
    .blendEnable = VK_FALSE,
    .colorWriteMask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT};

struct GraphicsPipelineDesc {
    VkShaderModule vertex = VK_NULL_HANDLE;
    VkShaderModule fragment = VK_NULL_HANDLE;
    // Chapter 05's checked code of those modules: when given, what the shaders read and write is
    // checked against this description (vertex inputs, colour outputs) before the driver sees it.
    const SpirvShader* vertexCode = nullptr;
    const SpirvShader* fragmentCode = nullptr;
    const VkSpecializationInfo* fragmentConstants = nullptr;
    std::vector<VkVertexInputBindingDescription> bindings; // empty: vertices come from gl_VertexIndex
    std::vector<VkVertexInputAttributeDescription> attributes;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    VkFrontFace frontFace = VK_FRONT_FACE_CLOCKWISE; // as seen on screen, with Vulkan's Y pointing down
    VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    float minSampleShading = 0.0f; // > 0: sample shading (the sampleRateShading feature), 1 = every sample
    VkPipelineColorBlendAttachmentState colourBlend = kNoBlending;
    // Without it the pipeline has no depth test.
    std::optional<VkPipelineDepthStencilStateCreateInfo> depthStencil;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    // With no renderPass: dynamic rendering into the attachments of this description (their formats).
    const RenderPassDesc* rendering = nullptr;
};
//< builder
Pipeline createGraphicsPipeline(VkDevice device, VkPipelineCache cache, const GraphicsPipelineDesc& desc);

// Viewport and scissor are dynamic state in these pipelines: set them to the whole image.
void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);

} // namespace vkt
