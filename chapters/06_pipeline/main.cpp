// Chapter 06: the graphics pipeline — the first triangle.
//
// Adds: a complete graphics pipeline (shader stages, input assembly, dynamic viewport and scissor,
// rasterization with back-face culling, the multisample state, colour blending, pipeline layout),
// and one draw. New here (pipeline.*): the pipeline description and creation. Builds on chapters
// 01-05.
#include "app.hpp"
#include "pass_target.hpp"
#include "pipeline.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "setup.hpp"
#include "shader.hpp"

namespace {

const vkt::ChapterInfo kChapter{
    .name = "06_pipeline",
    .summary = "Draws the first triangle through a graphics pipeline.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
    .extraFlags = {vkt::kShaderDirFlag, vkt::kDynamicRenderingFlag},
};

// Linear; the tests' oracle uses the same documented value.
constexpr VkClearColorValue kBackground{{0.1f, 0.1f, 0.1f, 1.0f}};

void run(const vkt::Options& options) {
    const std::string dir = vkt::shaderDirectory(options);
    const vkt::SpirvShader vertexCode = vkt::loadSpirv(dir + "/triangle.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    const vkt::SpirvShader fragmentCode = vkt::loadSpirv(dir + "/triangle.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);

    vkt::DeviceRequirements needs{.requiredFeatures = {vkt::Feature::Synchronization2}};
    const bool dynamic = vkt::useDynamicRendering(options, needs);
    vkt::RenderApp app(kChapter, options, needs);
    vkt::FrameLoop& loop = app.loop;
    const VkDevice device = app.device.handle;
    vkt::PassTarget pass(device, vkt::colourPass(loop.format(), loop.finalLayout()), dynamic);
    //> pipeline
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(device); // no descriptors or push constants yet
    vkt::Pipeline pipeline;
    {
        // The shader modules are needed only while the pipeline is created (it keeps what it needs
        // of them), so they live in this block and are destroyed as soon as the pipeline exists.
        const vkt::ShaderModule vertex = vkt::createShaderModule(device, vertexCode);
        const vkt::ShaderModule fragment = vkt::createShaderModule(device, fragmentCode);
        pipeline = vkt::createGraphicsPipeline(device, VK_NULL_HANDLE, // no pipeline cache yet
                                               {.vertex = vertex,
                                                .fragment = fragment,
                                                .vertexCode = &vertexCode,
                                                .fragmentCode = &fragmentCode,
                                                .layout = layout,
                                                .renderPass = pass.renderPass(),
                                                .rendering = &pass.desc()});
    }
    //< pipeline

    while (const std::optional<vkt::Frame> frame = loop.begin()) {
        //> draw
        const VkClearValue clear{.color = kBackground};
        loop.beginPass(*frame, "triangle");
        pass.begin(loop, frame->cmd, frame->imageIndex, {frame->image, frame->view}, frame->extent, {clear});
        vkCmdBindPipeline(frame->cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkt::setViewportAndScissor(frame->cmd, frame->extent);
        vkCmdDraw(frame->cmd, 3, 1, 0, 0); // three vertices, positions from gl_VertexIndex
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
