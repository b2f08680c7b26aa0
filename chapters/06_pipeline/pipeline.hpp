// Chapter 06: the graphics pipeline (one builder for the giant create-info) and a pipeline cache
// kept in the user's cache folder.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace vkt {

class Device;

//> builder
struct GraphicsPipelineDesc {
    VkShaderModule vertex = VK_NULL_HANDLE;
    VkShaderModule fragment = VK_NULL_HANDLE;
    const VkSpecializationInfo* fragmentConstants = nullptr;
    std::vector<VkVertexInputBindingDescription> bindings;     // empty: vertices come from gl_VertexIndex
    std::vector<VkVertexInputAttributeDescription> attributes;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    VkFrontFace frontFace = VK_FRONT_FACE_CLOCKWISE; // as seen on screen, with Vulkan's Y pointing down
    VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool blend = false; // premultiplied-free "over" alpha blending when true
    // Chapter 09: the depth test. Standard depth: LESS against a buffer cleared to 1; reverse-Z:
    // GREATER against a buffer cleared to 0.
    bool depthTest = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkRenderPass renderPass = VK_NULL_HANDLE;
};
//< builder
VkPipeline createGraphicsPipeline(VkDevice device, VkPipelineCache cache, const GraphicsPipelineDesc& desc);

// Viewport and scissor are dynamic state in these pipelines: set them to the whole image.
void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);

// What a pipeline's shaders may access: descriptor set layouts and push-constant ranges.
VkPipelineLayout createPipelineLayout(VkDevice device, const std::vector<VkDescriptorSetLayout>& setLayouts = {},
                                      const std::vector<VkPushConstantRange>& pushRanges = {});

// A VkPipelineCache loaded from and saved to <cache dir>/vulkan-chapters/pipeline-<vendor>-<device>.bin.
// A file whose header belongs to another device or driver, or is corrupt, is ignored with a warning.
class PipelineCache {
public:
    explicit PipelineCache(const Device& device);
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;
    ~PipelineCache(); // saves, then destroys

    VkPipelineCache handle = VK_NULL_HANDLE;
    std::string path;
    bool loaded = false; // a valid cache file was used

private:
    VkDevice device_;
};

// The user's cache folder: $XDG_CACHE_HOME, else $HOME/.cache.
std::string userCacheDirectory();

} // namespace vkt
