#include "buffers.hpp"

#include "device.hpp"
#include "error.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

namespace vkt {

//> buffer-barrier
void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, const BufferAccess& from, const BufferAccess& to,
                   uint32_t fromFamily, uint32_t toFamily) {
    const VkBufferMemoryBarrier2 b{.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                                   .srcStageMask = from.stage,
                                   .srcAccessMask = from.access,
                                   .dstStageMask = to.stage,
                                   .dstAccessMask = to.access,
                                   .srcQueueFamilyIndex = fromFamily,
                                   .dstQueueFamilyIndex = toFamily,
                                   .buffer = buffer,
                                   .offset = 0,
                                   .size = VK_WHOLE_SIZE};
    const VkDependencyInfo dep{
        .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .bufferMemoryBarrierCount = 1, .pBufferMemoryBarriers = &b};
    vkCmdPipelineBarrier2(cmd, &dep);
}
//< buffer-barrier

//> upload
Buffer uploadBuffer(Submitter& submitter, const void* bytes, VkDeviceSize size, VkBufferUsageFlags usage,
                    VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    const Device& device = submitter.device;
    if (size == 0) throw Error("uploadBuffer: nothing to upload");
    Buffer staging = createBuffer(device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    std::memcpy(staging.mapped, bytes, size);
    Buffer buffer =
        createBuffer(device, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);

    const VkBufferCopy region{0, 0, size};
    if (!device.families.transfer) {
        // One queue does everything: copy, then make the copy visible to the first use.
        submitter.submitAndWait([&](VkCommandBuffer cmd) {
            vkCmdCopyBuffer(cmd, staging.handle, buffer.handle, 1, &region);
            bufferBarrier(cmd, buffer.handle, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                          {dstStage, dstAccess});
        });
        return buffer;
    }
    // A dedicated transfer family: the buffer is EXCLUSIVE to one family at a time, so the transfer
    // queue releases it and the graphics queue acquires it, with matching barriers on both sides.
    const uint32_t from = *device.families.transfer, to = device.families.graphics;
    submitter.submitAndWait(from, [&](VkCommandBuffer cmd) {
        vkCmdCopyBuffer(cmd, staging.handle, buffer.handle, 1, &region);
        bufferBarrier(cmd, buffer.handle, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT}, {}, from,
                      to); // release: the destination scope is ignored here
    });
    submitter.submitAndWait(to, [&](VkCommandBuffer cmd) {
        bufferBarrier(cmd, buffer.handle, {}, {dstStage, dstAccess}, from, to); // acquire: the source scope is ignored
    });
    return buffer;
}
//< upload

void GpuMesh::bind(VkCommandBuffer cmd) const {
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices.handle, &offset);
    vkCmdBindIndexBuffer(cmd, indices.handle, 0, indexType);
}

std::vector<Buffer> createUniformBuffers(const Device& device, VkDeviceSize size, uint32_t count) {
    std::vector<Buffer> buffers;
    for (uint32_t i = 0; i < count; ++i)
        buffers.push_back(createBuffer(device, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT));
    return buffers;
}

void writeBufferDescriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer) {
    const VkDescriptorBufferInfo info{buffer, 0, VK_WHOLE_SIZE};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set,
                                     .dstBinding = binding,
                                     .descriptorCount = 1,
                                     .descriptorType = type,
                                     .pBufferInfo = &info};
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

void writeUniformDescriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, const Buffer& buffer) {
    writeBufferDescriptor(device, set, binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffer.handle);
}

glm::mat4 perspectiveVulkan(float fovyRadians, float aspect, float zNear, float zFar) {
    glm::mat4 p = glm::perspective(fovyRadians, aspect, zNear, zFar);
    p[1][1] *= -1.0f;
    return p;
}

GraphicsPipelineDesc meshPipelineDesc(const ShaderModule& vertex, const ShaderModule& fragment,
                                      const SpirvShader& vertexCode, const SpirvShader& fragmentCode,
                                      VkPipelineLayout layout, const PassTarget& pass) {
    const auto attributes = Vertex::attributes();
    return {.vertex = vertex,
            .fragment = fragment,
            .vertexCode = &vertexCode,
            .fragmentCode = &fragmentCode,
            .bindings = {Vertex::binding()},
            .attributes = {attributes.begin(), attributes.end()},
            .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
            .layout = layout,
            .renderPass = pass.renderPass(),
            .rendering = &pass.desc()};
}

void drawMesh(VkCommandBuffer cmd, VkExtent2D extent, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
              const GpuMesh& mesh, const shared::DrawPush& push) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    setViewportAndScissor(cmd, extent);
    mesh.bind(cmd);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, &push);
    vkCmdDrawIndexed(cmd, mesh.indexCount, 1, 0, 0, 0);
}

} // namespace vkt
