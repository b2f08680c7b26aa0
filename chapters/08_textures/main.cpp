// Chapter 08: images, staging, layout transitions, mipmaps, samplers.
//
// Adds: an image file decoded with stb_image into an _SRGB texture (colour data), uploaded through
// a staging buffer with synchronization2 layout transitions, a mip chain generated on the GPU with
// vkCmdBlitImage (when the format supports linear blits), and a sampler with the filter and
// anisotropy asked for. It draws a textured quad: flat, one texel per pixel, or seen at a grazing
// angle where mipmaps and anisotropic filtering make their difference.
// New here (texture.*): image files decoded with stb_image, textures with GPU mip chains, samplers
// and their owner, combined image sampler descriptors, mip-level read-back. Builds on 01-07.
#include "app.hpp"
#include "buffers.hpp"
#include "error.hpp"
#include "pipeline.hpp"
#include "pipeline_cache.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "setup.hpp"
#include "shader.hpp"
#include "shared.h"
#include "texture.hpp"
#include "untrusted.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <cstring>

namespace {

const vkt::ChapterInfo kChapter{
    .name = "08_textures",
    .summary = "A textured quad: image loading, mipmaps generated on the GPU, samplers.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
    .extraFlags = {{"--texture", "FILE", "the image to draw (default: assets/textures/tiles.png)"},
                   {"--view", "flat|grazing",
                    "flat: one texel per pixel, size = the image's; grazing: a floor to the horizon (default)"},
                   {"--filter", "nearest|linear", "texture filter (default linear)"},
                   {"--anisotropy", "N",
                    "maximum anisotropy, 1 = off (default: the device's maximum, when it has the feature)"},
                   {"--no-mipmaps", "", "sample level 0 only"},
                   {"--dump-mips", "DIR", "write every mip level as DIR/mipN.png", true, "mip*.png"},
                   vkt::kShaderDirFlag,
                   vkt::kDynamicRenderingFlag},
};

constexpr VkClearColorValue kBackground{{0.1f, 0.1f, 0.1f, 1.0f}};

//> quads
// The flat quad covers clip space exactly, so with identity matrices and a framebuffer of the
// image's size each pixel centre samples one texel centre. The grazing quad is a floor 32 units
// deep with the texture repeated 3 x 16 times: far away many texels fall into one pixel.
struct View {
    std::vector<vkt::Vertex> vertices;
    vkt::shared::FrameUniforms transforms;
};
View makeView(bool flat, VkExtent2D extent) {
    const glm::vec3 white{1, 1, 1}, up{0, 1, 0};
    if (flat)
        return {{{{-1, -1, 0}, {0, 0, 1}, {0, 0}, white},
                 {{1, -1, 0}, {0, 0, 1}, {1, 0}, white},
                 {{1, 1, 0}, {0, 0, 1}, {1, 1}, white},
                 {{-1, 1, 0}, {0, 0, 1}, {0, 1}, white}},
                {glm::mat4(1), glm::mat4(1), glm::mat4(1)}};
    return {{{{-3, 0, 2}, up, {0, 16}, white},
             {{3, 0, 2}, up, {3, 16}, white},
             {{3, 0, -30}, up, {3, 0}, white},
             {{-3, 0, -30}, up, {0, 0}, white}},
            {glm::mat4(1), glm::lookAt(glm::vec3(0, 0.4f, 2.5f), glm::vec3(0, 0, -10), up),
             vkt::perspectiveVulkan(glm::radians(60.0f), float(extent.width) / float(extent.height), 0.1f, 100.0f)}};
}
//< quads

void run(const vkt::Options& options) {
    const std::string viewName = options.value("--view", "grazing");
    if (viewName != "flat" && viewName != "grazing")
        throw vkt::UsageError("--view expects flat or grazing, got " + vkt::quote(viewName, 120, '\''));
    const std::string filterName = options.value("--filter", "linear");
    if (filterName != "nearest" && filterName != "linear")
        throw vkt::UsageError("--filter expects nearest or linear, got " + vkt::quote(filterName, 120, '\''));
    const bool flat = viewName == "flat";
    const std::string dir = vkt::shaderDirectory(options);
    const vkt::SpirvShader vertexCode = vkt::loadSpirv(dir + "/mesh.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    const vkt::SpirvShader fragmentCode = vkt::loadSpirv(dir + "/textured.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);

    //> load
    // Decode the file before any Vulkan object exists: a bad file is one clear error.
    const std::string path = options.value("--texture", vkt::buildDirectory() + "/assets/textures/tiles.png");
    const vkt::Image8 pixels = vkt::loadImageFile(path);
    std::printf("texture %s: %ux%u\n", vkt::printable(path, 300).c_str(), pixels.width, pixels.height);
    //< load

    vkt::Options sized = options; // the flat view draws one texel per pixel
    if (flat && !sized.size) sized.size = vkt::Extent2D{pixels.width, pixels.height};
    vkt::DeviceRequirements needs{.requiredFeatures = {vkt::Feature::Synchronization2},
                                  .optionalFeatures = {vkt::Feature::SamplerAnisotropy}};
    const bool dynamic = vkt::useDynamicRendering(options, needs);
    vkt::RenderApp app(kChapter, sized, needs);
    vkt::FrameLoop& loop = app.loop;
    const VkDevice device = app.device.handle;
    vkt::Submitter submitter(app.device); // uploads and read-backs outside the frame loop

    //> texture
    const vkt::Texture texture =
        vkt::createTexture(submitter, pixels, {.srgb = true, .mipmaps = !options.has("--no-mipmaps")});
    const float maxAnisotropy =
        app.device.has(vkt::Feature::SamplerAnisotropy) ? app.device.info.limits.maxSamplerAnisotropy : 1.0f;
    const float anisotropy =
        static_cast<float>(options.uintValue("--anisotropy", static_cast<uint32_t>(maxAnisotropy), 1, 64));
    const vkt::Sampler sampler =
        vkt::createSampler(app.device, {.filter = filterName == "nearest" ? VK_FILTER_NEAREST : VK_FILTER_LINEAR,
                                        .anisotropy = anisotropy,
                                        .mipLevels = texture.image.mipLevels});
    std::printf("%u mip level(s), %s filter, anisotropy %g\n", texture.image.mipLevels, filterName.c_str(),
                filterName == "linear" ? static_cast<double>(std::min(anisotropy, maxAnisotropy)) : 1.0);
    //< texture
    std::vector<vkt::OutputFile> mips; // written with the run's other outputs, all or nothing
    if (options.has("--dump-mips"))
        for (uint32_t level = 0; level < texture.image.mipLevels; ++level)
            mips.push_back({options.value("--dump-mips", "") + "/mip" + std::to_string(level) + ".png",
                            vkt::encodePng(vkt::readTextureLevel(submitter, texture, level))});

    View view = makeView(flat, loop.extent());
    const vkt::GpuMesh quad = vkt::uploadMesh(submitter, view.vertices, std::vector<uint16_t>{0, 1, 2, 2, 3, 0});
    const std::vector<vkt::Buffer> uniforms =
        vkt::createUniformBuffers(app.device, sizeof(vkt::shared::FrameUniforms), vkt::kFramesInFlight);

    //> descriptors
    // Binding 1 is new: a combined image sampler, read by the fragment shader.
    const std::vector<VkDescriptorSetLayoutBinding> bindings = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    const vkt::DescriptorSetLayout setLayout = vkt::createSetLayout(device, bindings);
    const vkt::DescriptorPool pool = vkt::createPoolFor(device, bindings, vkt::kFramesInFlight);
    const std::vector<VkDescriptorSet> sets = vkt::allocateSets(device, pool, setLayout, vkt::kFramesInFlight);
    for (uint32_t i = 0; i < vkt::kFramesInFlight; ++i) {
        vkt::writeUniformDescriptor(device, sets[i], 0, uniforms[i]);
        vkt::writeSamplerDescriptor(device, sets[i], 1, texture.image.view, sampler);
    }
    //< descriptors
    const VkPushConstantRange pushRange{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(vkt::shared::DrawPush)};
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(device, {setLayout}, {pushRange});

    vkt::PipelineCache cache(app.device);
    vkt::PassTarget pass(device, vkt::colourPass(loop.format(), loop.finalLayout()), dynamic);
    const vkt::Pipeline pipeline = [&] { // the modules live only while the pipeline is made (chapter 06)
        const vkt::ShaderModule vertex = vkt::createShaderModule(device, vertexCode);
        const vkt::ShaderModule fragment = vkt::createShaderModule(device, fragmentCode);
        vkt::GraphicsPipelineDesc desc =
            vkt::meshPipelineDesc(vertex, fragment, vertexCode, fragmentCode, layout, pass);
        desc.cullMode = VK_CULL_MODE_NONE; // a quad, seen from either side
        return vkt::createGraphicsPipeline(device, cache.handle, desc);
    }();

    while (const std::optional<vkt::Frame> frame = loop.begin()) {
        view.transforms = makeView(flat, frame->extent).transforms; // the aspect ratio follows the window
        std::memcpy(uniforms[frame->slot].mapped, &view.transforms, sizeof view.transforms);
        const vkt::shared::DrawPush push{.tint = {1, 1, 1, 1}, .exposure = 1.0f};
        const VkClearValue clear{.color = kBackground};
        loop.beginPass(*frame, "textured quad");
        pass.begin(loop, frame->cmd, frame->imageIndex, {frame->image, frame->view}, frame->extent, {clear});
        vkt::drawMesh(frame->cmd, frame->extent, pipeline, layout, sets[frame->slot], quad, push);
        pass.end(frame->cmd);
        loop.endPass(*frame);
        loop.end(*frame, vkt::renderPassResult(loop.finalLayout()));
    }
    app.finish(std::move(mips));
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
