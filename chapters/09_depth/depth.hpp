// Chapter 09: the depth buffer — its format, its image, and the projections of standard depth and
// reverse-Z.
#pragma once

#include "barriers.hpp"
#include "memory.hpp"
#include "render_pass.hpp"

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <functional>
#include <string>
#include <vector>

namespace vkt {

class Device;

// The first candidate that `canAttach` accepts as an optimal-tiling depth attachment, or
// VK_FORMAT_UNDEFINED. Pure, so the fallbacks are unit-tested.
VkFormat chooseDepthFormat(const std::vector<VkFormat>& candidates, const std::function<bool(VkFormat)>& canAttach);
// D32_SFLOAT first (the precision reverse-Z needs), then D32_SFLOAT_S8_UINT, D24_UNORM_S8_UINT, D16_UNORM.
VkFormat chooseDepthFormat(const Device& device);
// --depth-format: "d32" (D32_SFLOAT), "d24" (D24_UNORM_S8_UINT, else X8_D24_UNORM_PACK32) or "d16"
// (D16_UNORM), in order of preference; vkt::UsageError for another name.
std::vector<VkFormat> depthFormatCandidates(const std::string& name);
// The first of them the device can attach; vkt::Error when it can attach none.
VkFormat depthFormatNamed(const Device& device, const std::string& name);
const char* depthFormatName(VkFormat format); // "D32_SFLOAT", ...

//> add-depth
// Adds a depth attachment to chapter 04's pass (same sample count as the colour), cleared every
// frame and not stored, and makes the pass wait for the previous frame's depth tests: all frames
// in flight share one depth image. Returns the attachment's index in the framebuffer.
uint32_t addDepth(RenderPassDesc& desc, VkFormat format);
//< add-depth

Image createDepthImage(const Device& device, VkExtent2D extent, VkFormat format,
                       VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

//> depth-modes
struct DepthMode {
    bool reverseZ = false;
    float clearValue() const { return reverseZ ? 0.0f : 1.0f; } // the far end of the range
    VkCompareOp compare() const { return reverseZ ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS; }
};

// The depth test of a pipeline (chapter 06's GraphicsPipelineDesc::depthStencil): test and write,
// with the comparison of `mode`.
VkPipelineDepthStencilStateCreateInfo depthState(DepthMode mode);

// A Vulkan projection (depth 0..1, +Y up on screen). Standard: near -> 0, far -> 1. Reverse-Z:
// near -> 1, far -> 0, where floating point's dense values near 0 meet the far distances that
// need them; zFar = 0 there means an infinite far plane.
glm::mat4 perspectiveDepth(float fovyRadians, float aspect, float zNear, float zFar, bool reverseZ);
//< depth-modes

} // namespace vkt
