// The depth-precision sweep: for standard depth and reverse-Z, at distances 10, 100, 1000 and
// 10000, the smallest separation between two surfaces that the depth buffer still resolves.
// It uses chapter 09's depth attachment, depth test and projections on a 32x32 offscreen target.
//
//   depth_sweep --csv FILE.csv [--validation MODE] [--device INDEX]
#include "app.hpp"
#include "depth.hpp"
#include "error.hpp"
#include "pipeline.hpp"
#include "render_app.hpp"
#include "shared.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace {

const vkt::ChapterInfo kTool{
    .name = "depth_sweep",
    .summary = "Measures the smallest depth separation that standard depth and reverse-Z resolve.",
    .groups = vkt::kDeviceFlags,
    .extraFlags = {{"--csv", "FILE.csv", "where to write mode,z,smallest_resolved_delta,relative"},
                   vkt::kShaderDirFlag},
};

constexpr float kFovy = 1.0471975512f; // 60 degrees
constexpr glm::vec4 kNear{0.9f, 0.1f, 0.1f, 1}, kFar{0.1f, 0.8f, 0.1f, 1};

void run(const vkt::Options& options) {
    const std::string csvPath = options.value("--csv", "");
    if (csvPath.empty()) throw vkt::UsageError("--csv FILE.csv is required");
    const std::string dir = vkt::shaderDirectory(options);
    const vkt::SpirvShader vertexCode = vkt::loadSpirv(dir + "/depth_pair.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    const vkt::SpirvShader fragmentCode = vkt::loadSpirv(dir + "/flat_colour.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);

    vkt::Options render = options; // a small offscreen target: only the colours matter
    render.headless = true;
    render.size = vkt::Extent2D{32, 32};
    render.frames = 1000000; // the sweep ends the loop itself
    vkt::RenderApp app(kTool, render, {.requiredFeatures = {vkt::Feature::Synchronization2}});
    vkt::FrameLoop& loop = app.loop;
    const VkDevice device = app.device.handle;

    const VkFormat depthFormat = vkt::chooseDepthFormat(app.device);
    vkt::RenderPassDesc passDesc = vkt::colourPass(loop.format(), loop.finalLayout());
    vkt::addDepth(passDesc, depthFormat);
    const vkt::RenderPass renderPass = vkt::createRenderPass(device, passDesc);
    vkt::Image depthImage;
    vkt::FramebufferSet framebuffers(
        device, renderPass,
        [&](VkExtent2D extent) { depthImage = vkt::createDepthImage(app.device, extent, depthFormat); },
        [&](VkImageView target) {
            return std::vector<VkImageView>{target, depthImage.view};
        });

    const VkPushConstantRange pushRange{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(vkt::shared::DepthPairPush)};
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(device, {}, {pushRange});
    const vkt::ShaderModule vertex = vkt::createShaderModule(device, vertexCode);
    const vkt::ShaderModule fragment = vkt::createShaderModule(device, fragmentCode);
    auto makePipeline = [&](vkt::DepthMode mode) {
        return vkt::createGraphicsPipeline(device, VK_NULL_HANDLE,
                                           {.vertex = vertex,
                                            .fragment = fragment,
                                            .vertexCode = &vertexCode,
                                            .fragmentCode = &fragmentCode,
                                            .cullMode = VK_CULL_MODE_NONE,
                                            .depthStencil = vkt::depthState(mode),
                                            .layout = layout,
                                            .renderPass = renderPass});
    };
    const vkt::Pipeline pipelines[2] = {makePipeline({false}), makePipeline({true})};

    // Two surfaces at `first` and `second` distance, drawn in that order; true when the far
    // (green) one shows anywhere.
    auto farShows = [&](bool reverse, double first, double second, bool nearFirst) {
        const std::optional<vkt::Frame> frame = loop.begin();
        if (!frame) throw vkt::Error("the frame loop ended early");
        const vkt::DepthMode mode{reverse};
        // Standard depth: near 0.1, far 100000. Reverse-Z: near 0.1 and no far plane.
        const glm::mat4 projection = vkt::perspectiveDepth(kFovy, 1.0f, 0.1f, reverse ? 0.0f : 1e5f, reverse);
        vkt::beginRenderPass(frame->cmd, renderPass, framebuffers.get(loop, frame->imageIndex), frame->extent,
                             {{.color = {{0, 0, 0, 1}}}, {.depthStencil = {mode.clearValue(), 0}}});
        vkCmdBindPipeline(frame->cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[reverse ? 1 : 0]);
        vkt::setViewportAndScissor(frame->cmd, frame->extent);
        for (const double distance : {first, second}) {
            const bool isNear = (distance == first) == nearFirst;
            const vkt::shared::DepthPairPush push{
                .projection = projection, .colour = isNear ? kNear : kFar, .distance = static_cast<float>(distance)};
            vkCmdPushConstants(frame->cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, &push);
            vkCmdDraw(frame->cmd, 3, 1, 0, 0);
        }
        vkCmdEndRenderPass(frame->cmd);
        loop.end(*frame, vkt::renderPassResult(loop.finalLayout()), /*readbackAlways=*/true);
        const vkt::Image8 image = loop.lastImage();
        for (size_t p = 0; p < image.rgba.size(); p += 4)
            if (image.rgba[p + 1] > image.rgba[p]) return true;
        return false;
    };

    //> sweep
    // Near surface (red) at z, far surface (green) at z + delta. Resolved: no green pixel whichever
    // is drawn first (with equal depths the first drawn would win one of the two orders). Halve
    // delta until it fails; keep the last one that passed.
    std::string csv = "mode,z,smallest_resolved_delta,relative\n";
    for (const bool reverse : {false, true}) {
        for (const double z : {10.0, 100.0, 1000.0, 10000.0}) {
            double resolved = std::nan("");
            for (int k = 1; k <= 48; ++k) {
                const double delta = z * std::ldexp(1.0, -k);
                if (farShows(reverse, z, z + delta, true) || farShows(reverse, z + delta, z, false)) break;
                resolved = delta;
            }
            std::printf("%-8s z = %-6g smallest resolved separation %-12.6g (%.3g of z)\n",
                        reverse ? "reverse" : "standard", z, resolved, resolved / z);
            char row[128];
            std::snprintf(row, sizeof row, "%s,%g,%g,%g\n", reverse ? "reverse-z" : "standard", z, resolved,
                          resolved / z);
            csv += row;
        }
    }
    //< sweep
    loop.waitIdle();
    vkt::writeFileAtomically(csvPath, csv);
    std::printf("wrote %s\n", csvPath.c_str());
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kTool, run);
}
