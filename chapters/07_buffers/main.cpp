// Chapter 07: vertex, index and uniform buffers, staging, descriptors, push constants, and the
// pipeline cache kept between runs.
//
// Adds: a cube as an indexed mesh in device-local vertex and index buffers, uploaded through a
// staging buffer (on the dedicated transfer queue, with an ownership transfer, where one exists);
// a uniform buffer per frame in flight with the model, view and projection matrices; a descriptor
// set per frame pointing at it; push constants for a per-draw tint and exposure. --dt makes the
// spin deterministic. New here (buffers.*): the vertex layout, staging uploads, meshes, uniform
// buffers, descriptor set layouts, pools and sets, and the Vulkan projection; shaders/shared.h
// holds the layouts GLSL and C++ share; the pipeline cache file (pipeline_cache.*). Builds on
// chapters 01-06.
#include "app.hpp"
#include "buffers.hpp"
#include "error.hpp"
#include "options.hpp"
#include "pipeline.hpp"
#include "pipeline_cache.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "setup.hpp"
#include "shader.hpp"
#include "shared.h"
#include "untrusted.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <cstring>

namespace {

const vkt::ChapterInfo kChapter{
    .name = "07_buffers",
    .summary = "A spinning cube from vertex, index and uniform buffers.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
    .extraFlags = {{"--exposure", "X", "push-constant multiplier of the colour, 0..4 (default 1)"},
                   vkt::kShaderDirFlag,
                   vkt::kDynamicRenderingFlag},
};

constexpr VkClearColorValue kBackground{{0.1f, 0.1f, 0.1f, 1.0f}};

// Six faces, four vertices each (a face has its own normal and colour), wound counter-clockwise
// as seen from outside. 24 vertices, 36 indices instead of 36 vertices.
std::vector<vkt::Vertex> cubeVertices() {
    struct Face {
        glm::vec3 normal, u, v, colour;
    };
    const Face faces[] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}, {0.9f, 0.2f, 0.2f}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0.2f, 0.8f, 0.8f}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}, {0.2f, 0.8f, 0.2f}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}, {0.8f, 0.2f, 0.8f}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0.2f, 0.3f, 0.9f}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}, {0.9f, 0.8f, 0.2f}},
    };
    std::vector<vkt::Vertex> vertices;
    for (const Face& f : faces)
        for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            vertices.push_back({0.5f * (f.normal + c.x * f.u + c.y * f.v), f.normal, 0.5f * (c + 1.0f), f.colour});
    return vertices;
}
//> cube-indices
std::vector<uint16_t> cubeIndices() {
    std::vector<uint16_t> indices;
    for (uint16_t f = 0; f < 6; ++f)
        for (uint16_t i : {0, 1, 2, 2, 3, 0}) indices.push_back(static_cast<uint16_t>(4 * f + i));
    return indices;
}
//< cube-indices

//> transforms
// The tests compute the same transforms independently: they are the chapter's specification.
vkt::shared::FrameUniforms transforms(double seconds, VkExtent2D extent) {
    const float angle = static_cast<float>(seconds * 0.9);
    return {
        .model = glm::rotate(glm::mat4(1), angle, {0, 1, 0}) * glm::rotate(glm::mat4(1), 0.4f, {1, 0, 0}),
        .view = glm::lookAt(glm::vec3(0, 1.2f, 3), glm::vec3(0), glm::vec3(0, 1, 0)),
        .projection =
            vkt::perspectiveVulkan(glm::radians(50.0f), float(extent.width) / float(extent.height), 0.1f, 10.0f),
    };
}
//< transforms

void run(const vkt::Options& options) {
    const auto exposure = vkt::parseDouble(options.value("--exposure", "1"));
    if (!exposure || *exposure < 0 || *exposure > 4) throw vkt::UsageError("--exposure expects a number in [0, 4]");
    const std::string dir = vkt::shaderDirectory(options);
    const vkt::SpirvShader vertexCode = vkt::loadSpirv(dir + "/mesh.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    const vkt::SpirvShader fragmentCode = vkt::loadSpirv(dir + "/mesh.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);

    vkt::DeviceRequirements needs{.requiredFeatures = {vkt::Feature::Synchronization2}};
    const bool dynamic = vkt::useDynamicRendering(options, needs);
    vkt::RenderApp app(kChapter, options, needs);
    vkt::FrameLoop& loop = app.loop;
    const VkDevice device = app.device.handle;
    vkt::Submitter submitter(app.device); // uploads and read-backs outside the frame loop

    //> buffers
    // Vertex and index buffers in device-local memory, each filled through a staging buffer.
    const std::vector<vkt::Vertex> vertices = cubeVertices();
    const std::vector<uint16_t> indices = cubeIndices(); // 16-bit indices: fewer bytes for small meshes
    const vkt::GpuMesh cube = vkt::uploadMesh(submitter, vertices, indices);
    // One uniform buffer per frame in flight: the CPU writes frame N+1's while the GPU reads frame N's.
    const std::vector<vkt::Buffer> uniforms =
        vkt::createUniformBuffers(app.device, sizeof(vkt::shared::FrameUniforms), vkt::kFramesInFlight);
    std::printf("uploaded %zu vertices and %zu indices%s\n", vertices.size(), indices.size(),
                app.device.families.transfer ? " on the dedicated transfer queue" : "");
    //< buffers

    //> descriptors
    const std::vector<VkDescriptorSetLayoutBinding> bindings = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}};
    const vkt::DescriptorSetLayout setLayout = vkt::createSetLayout(device, bindings);
    const vkt::DescriptorPool pool = vkt::createPoolFor(device, bindings, vkt::kFramesInFlight);
    const std::vector<VkDescriptorSet> sets = vkt::allocateSets(device, pool, setLayout, vkt::kFramesInFlight);
    for (uint32_t i = 0; i < vkt::kFramesInFlight; ++i) vkt::writeUniformDescriptor(device, sets[i], 0, uniforms[i]);
    // The push-constant range must cover the shader's block: the C++ struct is that block (shared.h).
    const VkPushConstantRange pushRange{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(vkt::shared::DrawPush)};
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(device, {setLayout}, {pushRange});
    //< descriptors

    //> pipeline-cache
    // The pipeline is made through a cache that outlives the run (pipeline_cache.*, this folder).
    vkt::PipelineCache cache(app.device);
    std::printf("pipeline cache %s: %s\n", vkt::printable(cache.path, 300).c_str(), cache.loaded ? "loaded" : "new");
    //< pipeline-cache
    vkt::PassTarget pass(device, vkt::colourPass(loop.format(), loop.finalLayout()), dynamic);
    const vkt::Pipeline pipeline = [&] { // the modules live only while the pipeline is made (chapter 06)
        const vkt::ShaderModule vertex = vkt::createShaderModule(device, vertexCode);
        const vkt::ShaderModule fragment = vkt::createShaderModule(device, fragmentCode);
        return vkt::createGraphicsPipeline(
            device, cache.handle, vkt::meshPipelineDesc(vertex, fragment, vertexCode, fragmentCode, layout, pass));
    }();

    while (const std::optional<vkt::Frame> frame = loop.begin()) {
        //> draw
        // This slot's fence was waited on in begin(): the GPU is done with this uniform buffer.
        const vkt::shared::FrameUniforms frameData = transforms(frame->seconds, frame->extent);
        std::memcpy(uniforms[frame->slot].mapped, &frameData, sizeof frameData);
        const vkt::shared::DrawPush push{.tint = {1, 1, 1, 1}, .exposure = static_cast<float>(*exposure)};

        const VkClearValue clear{.color = kBackground};
        loop.beginPass(*frame, "cube");
        pass.begin(loop, frame->cmd, frame->imageIndex, {frame->image, frame->view}, frame->extent, {clear});
        // Pipeline, viewport and scissor, the cube's buffers, this slot's descriptor set, push constants:
        vkt::drawMesh(frame->cmd, frame->extent, pipeline, layout, sets[frame->slot], cube, push);
        pass.end(frame->cmd);
        loop.endPass(*frame);
        //< draw
        loop.end(*frame, vkt::renderPassResult(loop.finalLayout()));
    }
    app.finish();
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
