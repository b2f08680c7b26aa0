// Chapter 06: the graphics pipeline — the first triangle.
//
// Adds: a complete graphics pipeline (shader stages, input assembly, dynamic viewport and scissor,
// rasterization with back-face culling, multisampling with a resolve, colour blending, pipeline
// layout), and one draw. New here (pipeline.*): the pipeline description and creation, MSAA added
// to chapter 04's render pass. Builds on chapters 01-05.
#include "app.hpp"
#include "error.hpp"
#include "memory.hpp"
#include "pass_target.hpp"
#include "pipeline.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "shader.hpp"
#include "vk_text.hpp"

namespace {

const vkt::ChapterInfo kChapter{
    .name = "06_pipeline",
    .summary = "Draws the first triangle through a graphics pipeline, optionally with MSAA.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
    .extraFlags = {{"--msaa", "N", "samples per pixel: 1, 2, 4, 8 ... as the device offers (lavapipe: 1 or 4)"},
                   vkt::kShaderDirFlag,
                   vkt::kDynamicRenderingFlag},
};

// Linear; the tests' oracle uses the same documented value.
constexpr VkClearColorValue kBackground{{0.1f, 0.1f, 0.1f, 1.0f}};

void run(const vkt::Options& options) {
    const uint32_t msaa = options.uintValue("--msaa", 1, 1, 64);
    if ((msaa & (msaa - 1)) != 0) throw vkt::UsageError("--msaa expects a power of two, got " + std::to_string(msaa));
    const std::string dir = vkt::shaderDirectory(options);
    const vkt::SpirvShader vertexCode = vkt::loadSpirv(dir + "/triangle.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    const vkt::SpirvShader fragmentCode = vkt::loadSpirv(dir + "/triangle.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);

    vkt::DeviceRequirements needs{.requiredFeatures = {vkt::Feature::Synchronization2}};
    const bool dynamic = vkt::useDynamicRendering(options, needs);
    vkt::RenderApp app(kChapter, options, needs);
    vkt::FrameLoop& loop = app.loop;
    const VkDevice device = app.device.handle;
    const auto samples = static_cast<VkSampleCountFlagBits>(msaa);
    if ((app.device.info.limits.framebufferColorSampleCounts & samples) == 0)
        throw vkt::Error("--msaa " + std::to_string(msaa) + ": " + app.device.info.name + " offers " +
                         vkt::sampleCountsString(app.device.info.limits.framebufferColorSampleCounts) + " samples");

    vkt::RenderPassDesc passDesc = vkt::colourPass(loop.format(), loop.finalLayout());
    if (msaa > 1) vkt::addMultisampling(passDesc, samples);
    //> msaa-target
    // With MSAA the pass draws into a multisampled image of the target's size (recreated with the
    // swapchain) and resolves it into the target: attachment 0 multisampled, attachment 1 the target.
    // The pass calls the two functions below whenever the target's images are made again: the first
    // with their new size, the second for each image's attachments. Both refer to msaaTarget (the
    // [&]), which is declared before the pass and so outlives it.
    vkt::Image msaaTarget;
    vkt::PassTarget pass(
        device, passDesc, dynamic,
        [&](VkExtent2D extent) {
            if (msaa > 1)
                msaaTarget = vkt::createImage2D(
                    app.device, extent, loop.format(),
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples);
        },
        [&](vkt::PassImage target) {
            return msaa > 1 ? std::vector<vkt::PassImage>{{msaaTarget.handle, msaaTarget.view}, target}
                            : std::vector<vkt::PassImage>{target};
        });
    //< msaa-target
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
                                                .samples = samples,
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
