// Chapter 07: vertex, index and uniform buffers, staging uploads (with a queue-family ownership
// transfer when a dedicated transfer queue exists), descriptor sets, and the camera transforms.
#pragma once

#include "barriers.hpp"
#include "descriptors.hpp"
#include "memory.hpp"
#include "pass_target.hpp"
#include "pipeline.hpp"
#include "shared.h"
#include "submitter.hpp"

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <vector>

namespace vkt {

class Device;

//> vertex
// The vertex of chapters 07-09. Binding 0, one struct per vertex; each attribute a location.
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec3 colour;

    static VkVertexInputBindingDescription binding() { return {0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}; }
    static std::array<VkVertexInputAttributeDescription, 4> attributes() {
        return {{{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                 {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                 {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
                 {3, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, colour)}}};
    }
    bool operator==(const Vertex&) const = default;
};
//< vertex
static_assert(sizeof(Vertex) == 44, "tightly packed: the attribute offsets above assume it");

// A stage and the accesses in it: one side of a buffer barrier.
struct BufferAccess {
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
};
// A barrier on the whole of `buffer`: what `from` did is finished and visible before `to` starts.
// With two different families it is half of an ownership transfer (release on the first family's
// queue, an identical acquire on the second's).
void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, const BufferAccess& from, const BufferAccess& to,
                   uint32_t fromFamily = VK_QUEUE_FAMILY_IGNORED, uint32_t toFamily = VK_QUEUE_FAMILY_IGNORED);

// A device-local buffer filled with `bytes` through a host-visible staging buffer. With a dedicated
// transfer family the copy runs there and ownership moves to the graphics family (release on the
// transfer queue, acquire on the graphics queue); `dstStage`/`dstAccess` name the first use.
Buffer uploadBuffer(Submitter& submitter, const void* bytes, VkDeviceSize size, VkBufferUsageFlags usage,
                    VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

template <typename T>
Buffer uploadBuffer(Submitter& submitter, const std::vector<T>& items, VkBufferUsageFlags usage,
                    VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    return uploadBuffer(submitter, items.data(), sizeof(T) * items.size(), usage, dstStage, dstAccess);
}

//> gpu-mesh
// An indexed mesh in device-local vertex and index buffers, ready to bind and draw.
struct GpuMesh {
    Buffer vertices;
    Buffer indices;
    uint32_t indexCount = 0;
    VkIndexType indexType = VK_INDEX_TYPE_UINT32;
    void bind(VkCommandBuffer cmd) const; // vertex buffer at binding 0, and the index buffer
};
template <typename Index>
GpuMesh uploadMesh(Submitter& submitter, const std::vector<Vertex>& vertices, const std::vector<Index>& indices) {
    static_assert(sizeof(Index) == 2 || sizeof(Index) == 4, "Vulkan indices are 16 or 32 bits");
    return {uploadBuffer(submitter, vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                         VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT),
            uploadBuffer(submitter, indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,
                         VK_ACCESS_2_INDEX_READ_BIT),
            static_cast<uint32_t>(indices.size()), sizeof(Index) == 2 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32};
}
//< gpu-mesh

//> mesh-pipeline
// Chapter 06's pipeline description for vkt::Vertex meshes, as chapters 07-09 draw them: the vertex
// input of Vertex, and counter-clockwise front faces (the projection's Y flip keeps outward faces
// counter-clockwise on screen). A chapter changes what it needs in the result.
GraphicsPipelineDesc meshPipelineDesc(const ShaderModule& vertex, const ShaderModule& fragment,
                                      const SpirvShader& vertexCode, const SpirvShader& fragmentCode,
                                      VkPipelineLayout layout, const PassTarget& pass);

// Records one draw of `mesh` over the whole image: the pipeline, dynamic viewport and scissor, the
// mesh's buffers, descriptor set 0 and the vertex stage's push constants.
void drawMesh(VkCommandBuffer cmd, VkExtent2D extent, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
              const GpuMesh& mesh, const shared::DrawPush& push);
//< mesh-pipeline

// Host-visible, coherent, mapped uniform buffers: one per frame in flight, so that the CPU writes
// frame N+1's while the GPU still reads frame N's.
std::vector<Buffer> createUniformBuffers(const Device& device, VkDeviceSize size, uint32_t count);
// Points `binding` of `set` at the whole of `buffer`, as a descriptor of `type` (uniform or storage).
void writeBufferDescriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer);
// Points `binding` of `set` at the whole of `buffer`, a uniform buffer.
void writeUniformDescriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, const Buffer& buffer);

//> projection
// GLM's perspective is OpenGL's: depth -1..1 and +Y up. Built with GLM_FORCE_DEPTH_ZERO_TO_ONE the
// depth is Vulkan's 0..1; flipping the Y scale makes +Y point up on screen in Vulkan's clip space.
glm::mat4 perspectiveVulkan(float fovyRadians, float aspect, float zNear, float zFar);
//< projection

} // namespace vkt
