// The depth-precision sweep: for standard depth and reverse-Z, at distances 10, 100, 1000 and
// 10000, the smallest separation between two surfaces that the depth buffer still resolves.
// It uses chapter 09's depth attachment, depth test and projections on a 32x32 offscreen target.
//
//   depth_sweep --csv FILE.csv [--validation MODE] [--device INDEX]
#include "app.hpp"
#include "depth.hpp"
#include "error.hpp"
#include "pipeline.hpp"
#include "readback.hpp"
#include "render_app.hpp"
#include "shared.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace {

const vkt::ChapterInfo kTool{
    .name = "depth_sweep",
    .summary = "Measures the smallest depth separation that standard depth and reverse-Z resolve.",
    .groups = vkt::kDeviceFlags,
    .extraFlags = {{"--csv", "FILE.csv", "where to write mode,format,z,smallest_resolved_delta,relative"},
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

    const vkt::ShaderModule vertex = vkt::createShaderModule(device, vertexCode);
    const vkt::ShaderModule fragment = vkt::createShaderModule(device, fragmentCode);
    const VkPushConstantRange pushRange{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(vkt::shared::DepthPairPush)};
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(device, {}, {pushRange});
    // One render pass, depth image and pair of pipelines per depth format the device can attach.
    struct Target {
        std::string name;
        VkFormat format;
        vkt::RenderPass renderPass;
        vkt::Image depthImage;
        std::unique_ptr<vkt::FramebufferSet> framebuffers;
        vkt::Pipeline pipelines[2];
    };
    std::vector<std::unique_ptr<Target>> targets;
    for (const char* name : {"d32", "d24", "d16"}) {
        VkFormat format = VK_FORMAT_UNDEFINED;
        try {
            format = vkt::depthFormatNamed(app.device, name);
        } catch (const vkt::Error& e) {
            std::printf("%s\n", e.what()); // not offered here: left out of the sweep
            continue;
        }
        auto t = std::make_unique<Target>();
        t->name = vkt::depthFormatName(format);
        t->format = format;
        vkt::RenderPassDesc passDesc = vkt::colourPass(loop.format(), loop.finalLayout());
        vkt::addDepth(passDesc, format);
        t->renderPass = vkt::createRenderPass(device, passDesc);
        Target* raw = t.get();
        t->framebuffers = std::make_unique<vkt::FramebufferSet>(
            device, t->renderPass,
            [&app, raw](VkExtent2D extent) {
                raw->depthImage = vkt::createDepthImage(app.device, extent, raw->format);
            },
            [raw](VkImageView target) {
                return std::vector<VkImageView>{target, raw->depthImage.view};
            });
        for (const bool reverse : {false, true})
            t->pipelines[reverse ? 1 : 0] = vkt::createGraphicsPipeline(device, VK_NULL_HANDLE,
                                                                        {.vertex = vertex,
                                                                         .fragment = fragment,
                                                                         .vertexCode = &vertexCode,
                                                                         .fragmentCode = &fragmentCode,
                                                                         .cullMode = VK_CULL_MODE_NONE,
                                                                         .depthStencil = vkt::depthState({reverse}),
                                                                         .layout = layout,
                                                                         .renderPass = t->renderPass});
        targets.push_back(std::move(t));
    }

    // Two surfaces at `first` and `second` distance, drawn in that order; true when the far
    // (green) one shows anywhere.
    vkt::Buffer readback;
    auto farShows = [&](const Target& t, bool reverse, double first, double second, bool nearFirst) {
        const std::optional<vkt::Frame> frame = loop.begin();
        if (!frame) throw vkt::Error("the frame loop ended early");
        const vkt::DepthMode mode{reverse};
        // Standard depth: near 0.1, far 100000. Reverse-Z: near 0.1 and no far plane.
        const glm::mat4 projection = vkt::perspectiveDepth(kFovy, 1.0f, 0.1f, reverse ? 0.0f : 1e5f, reverse);
        vkt::beginRenderPass(frame->cmd, t.renderPass, t.framebuffers->get(loop, frame->imageIndex), frame->extent,
                             {{.color = {{0, 0, 0, 1}}}, {.depthStencil = {mode.clearValue(), 0}}});
        vkCmdBindPipeline(frame->cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.pipelines[reverse ? 1 : 0]);
        vkt::setViewportAndScissor(frame->cmd, frame->extent);
        for (const double distance : {first, second}) {
            const bool isNear = (distance == first) == nearFirst;
            const vkt::shared::DepthPairPush push{
                .projection = projection, .colour = isNear ? kNear : kFar, .distance = static_cast<float>(distance)};
            vkCmdPushConstants(frame->cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, &push);
            vkCmdDraw(frame->cmd, 3, 1, 0, 0);
        }
        vkCmdEndRenderPass(frame->cmd);
        // Every frame is read back, into the sweep's own buffer (the loop keeps only the last).
        vkt::recordReadback(app.device, frame->cmd, frame->image, vkt::renderPassResult(loop.finalLayout()),
                            frame->extent, 4, readback);
        loop.end(*frame,
                 {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
        loop.waitIdle();
        readback.invalidate();
        const uint8_t* px = static_cast<const uint8_t*>(readback.mapped);
        const bool bgra = loop.format() == VK_FORMAT_B8G8R8A8_SRGB || loop.format() == VK_FORMAT_B8G8R8A8_UNORM;
        for (size_t p = 0; p < size_t(frame->extent.width) * frame->extent.height * 4; p += 4)
            if (px[p + 1] > px[bgra ? p + 2 : p]) return true; // green above red
        return false;
    };

    //> sweep
    // Near surface (red) at z, far surface (green) at z + delta. Resolved: no green pixel whichever
    // is drawn first (with equal depths the first drawn would win one of the two orders). Halve
    // delta until it fails; keep the last one that passed.
    std::string csv = "mode,format,z,smallest_resolved_delta,relative\n";
    for (const auto& t : targets)
        for (const bool reverse : {false, true}) {
            for (const double z : {10.0, 100.0, 1000.0, 10000.0}) {
                double resolved = std::nan("");
                for (int k = 1; k <= 48; ++k) {
                    const double delta = z * std::ldexp(1.0, -k);
                    if (farShows(*t, reverse, z, z + delta, true) || farShows(*t, reverse, z + delta, z, false)) break;
                    resolved = delta;
                }
                std::printf("%-8s %-20s z = %-6g smallest resolved separation %-12.6g (%.3g of z)\n",
                            reverse ? "reverse" : "standard", t->name.c_str(), z, resolved, resolved / z);
                char row[160];
                std::snprintf(row, sizeof row, "%s,%s,%g,%g,%g\n", reverse ? "reverse-z" : "standard", t->name.c_str(),
                              z, resolved, resolved / z);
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
