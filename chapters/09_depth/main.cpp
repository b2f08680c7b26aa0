// Chapter 09: the depth buffer, reverse-Z, OBJ models.
//
// Adds: a depth attachment (D32_SFLOAT first, with fallbacks) cleared every frame and tested per
// fragment; --reverse-z (clear to 0, compare GREATER, near mapped to 1, optionally an infinite far
// plane); OBJ models loaded with tinyobjloader (deduplicated vertices, computed normals when the
// file has none, one draw per material with its texture). --demo overlap draws two quads at
// known depths instead, nearest first, so that only the depth test can put the far one behind.
// (bench/depth_sweep measures the precision of both depth modes with the same code.)
// New here: depth formats, images, the depth attachment added to chapter 04's pass, the depth
// test of chapter 06's pipeline, standard and reverse-Z projections (depth.*); OBJ loading
// (model.*). Builds on chapters 01-08.
#include "app.hpp"
#include "buffers.hpp"
#include "depth.hpp"
#include "error.hpp"
#include "model.hpp"
#include "orbit_camera.hpp"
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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace {

const vkt::ChapterInfo kChapter{
    .name = "09_depth",
    .summary = "A textured OBJ model drawn with a depth buffer; standard depth or reverse-Z.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
    .extraFlags = {{"--model", "FILE.obj", "the model to draw (default: assets/models/torus.obj)"},
                   {"--texture", "FILE", "use this image instead of the materials' textures"},
                   {"--reverse-z", "", "near maps to 1, far to 0; clear to 0 and keep the GREATER depth"},
                   {"--infinite-far", "", "with --reverse-z: no far plane at all"},
                   {"--depth-format", "d32|d24|d16", "the depth buffer's format (default: the most precise offered)"},
                   {"--demo", "overlap|overlap-swapped", "two overlapping quads at known depths instead of the model"},
                   vkt::kCameraOrbitFlag,
                   vkt::kShaderDirFlag,
                   vkt::kDynamicRenderingFlag},
};

constexpr VkClearColorValue kBackground{{0.1f, 0.1f, 0.1f, 1.0f}};
const glm::vec3 kNearColour{0.9f, 0.1f, 0.1f}, kFarColour{0.1f, 0.8f, 0.1f};
constexpr float kQuadFovy = 1.0471975512f; // 60 degrees

//> screen-quad
// A quad facing the camera at distance z that covers the NDC rectangle [x0,x1] x [y0,y1] for the
// projection of kQuadFovy (Vulkan NDC: y = -1 is the top). Computed in double, rounded once.
void addScreenQuad(std::vector<vkt::Vertex>& out, double x0, double y0, double x1, double y1, double z, double aspect,
                   glm::vec3 colour) {
    const double t = std::tan(double(kQuadFovy) / 2.0);
    auto corner = [&](double x, double y) {
        return vkt::Vertex{{float(x * z * t * aspect), float(-y * z * t), float(-z)}, {0, 0, 1}, {0, 0}, colour};
    };
    // Top-left, bottom-left, bottom-right, top-right: counter-clockwise on screen.
    const vkt::Vertex tl = corner(x0, y0), bl = corner(x0, y1), br = corner(x1, y1), tr = corner(x1, y0);
    for (const vkt::Vertex& v : {tl, bl, br, br, tr, tl}) out.push_back(v);
}
//< screen-quad

// The model, its materials' textures, and where to look at it from.
struct Model {
    vkt::Mesh mesh;
    std::vector<vkt::Image8> images; // one per material (white when it has none), or the --texture
};

Model loadModel(const vkt::Options& options) {
    Model m;
    m.mesh = vkt::loadObj(options.value("--model", vkt::buildDirectory() + "/assets/models/torus.obj"));
    const vkt::Image8 white{1, 1, {255, 255, 255, 255}};
    if (options.has("--texture")) {
        m.images.push_back(vkt::loadImageFile(options.value("--texture", "")));
        return m;
    }
    for (const vkt::Material& mat : m.mesh.materials) {
        if (mat.diffuseTexture.empty()) {
            m.images.push_back(white);
            continue;
        }
        try {
            m.images.push_back(vkt::loadImageFile(mat.diffuseTexture));
        } catch (const vkt::Error& e) { // a model with a missing texture still draws
            vkt::warn("material " + vkt::quote(mat.name) + ": " + e.what() + "; drawing it untextured");
            m.images.push_back(white);
        }
    }
    m.images.push_back(white); // for triangles without a material
    return m;
}

void run(const vkt::Options& options) {
    const bool reverseZ = options.has("--reverse-z");
    const vkt::DepthMode depthMode{reverseZ};
    if (options.has("--infinite-far") && !reverseZ) throw vkt::UsageError("--infinite-far needs --reverse-z");
    if (options.has("--depth-format"))
        vkt::depthFormatCandidates(options.value("--depth-format", "")); // a bad name: exit 2 now
    const std::string demo = options.value("--demo", "");
    if (!demo.empty() && demo != "overlap" && demo != "overlap-swapped")
        throw vkt::UsageError("--demo expects overlap or overlap-swapped, got " + vkt::quote(demo, 120, '\''));
    const bool quads = !demo.empty();
    const std::string dir = vkt::shaderDirectory(options);
    const vkt::SpirvShader vertexCode = vkt::loadSpirv(dir + "/model.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    const vkt::SpirvShader fragmentCode = vkt::loadSpirv(dir + "/model.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);

    // Files first, before any Vulkan object: a bad model or image is one clear error.
    const Model model = quads ? Model{{}, {vkt::Image8{1, 1, {255, 255, 255, 255}}}} : loadModel(options);
    if (!quads)
        std::printf(
            "model: %zu vertices (%zu corners before deduplication), %zu triangles, %zu group(s), %zu material(s)%s\n",
            model.mesh.vertices.size(), model.mesh.faceCorners, model.mesh.indices.size() / 3, model.mesh.groups,
            model.mesh.materials.size(), model.mesh.normalsComputed ? ", normals computed" : "");

    vkt::DeviceRequirements needs{.requiredFeatures = {vkt::Feature::Synchronization2},
                                  .optionalFeatures = {vkt::Feature::SamplerAnisotropy}};
    const bool dynamic = vkt::useDynamicRendering(options, needs);
    vkt::RenderApp app(kChapter, options, needs);
    vkt::FrameLoop& loop = app.loop;
    const VkDevice device = app.device.handle;
    vkt::Submitter submitter(app.device); // uploads and read-backs outside the frame loop

    //> depth-setup
    const VkFormat depthFormat = options.has("--depth-format")
                                     ? vkt::depthFormatNamed(app.device, options.value("--depth-format", ""))
                                     : vkt::chooseDepthFormat(app.device);
    std::printf("depth format %s, %s%s\n", vkt::depthFormatName(depthFormat), reverseZ ? "reverse-Z" : "standard depth",
                options.has("--infinite-far") ? " with an infinite far plane" : "");
    vkt::Image depthImage; // one for all frames in flight: the pass's dependencies order their use of it
    vkt::RenderPassDesc passDesc = vkt::colourPass(loop.format(), loop.finalLayout());
    vkt::addDepth(passDesc, depthFormat); // attachment 1
    vkt::PassTarget pass(
        device, passDesc, dynamic,
        [&](VkExtent2D extent) { depthImage = vkt::createDepthImage(app.device, extent, depthFormat); },
        [&](vkt::PassImage target) {
            return std::vector<vkt::PassImage>{target, {depthImage.handle, depthImage.view}};
        });
    //< depth-setup

    // Textures: one per material. Set 0 holds the per-frame uniforms, set 1 a material's texture.
    std::vector<vkt::Texture> textures;
    uint32_t mipLevels = 1; // one sampler for all textures: it must reach the deepest level of any
    for (const vkt::Image8& image : model.images) {
        textures.push_back(vkt::createTexture(submitter, image, {}));
        mipLevels = std::max(mipLevels, textures.back().image.mipLevels);
    }
    const vkt::Sampler sampler = vkt::createSampler(
        app.device, {.anisotropy = app.device.info.limits.maxSamplerAnisotropy, .mipLevels = mipLevels});
    const std::vector<VkDescriptorSetLayoutBinding> frameBindings = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}};
    const std::vector<VkDescriptorSetLayoutBinding> materialBindings = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    const vkt::DescriptorSetLayout frameLayout = vkt::createSetLayout(device, frameBindings);
    const vkt::DescriptorSetLayout materialLayout = vkt::createSetLayout(device, materialBindings);
    const vkt::DescriptorPool framePool = vkt::createPoolFor(device, frameBindings, vkt::kFramesInFlight);
    const vkt::DescriptorPool materialPool = vkt::createPoolFor(device, materialBindings, uint32_t(textures.size()));
    const std::vector<vkt::Buffer> uniforms =
        vkt::createUniformBuffers(app.device, sizeof(vkt::shared::FrameUniforms), vkt::kFramesInFlight);
    const std::vector<VkDescriptorSet> frameSets =
        vkt::allocateSets(device, framePool, frameLayout, vkt::kFramesInFlight);
    for (uint32_t i = 0; i < vkt::kFramesInFlight; ++i)
        vkt::writeUniformDescriptor(device, frameSets[i], 0, uniforms[i]);
    const std::vector<VkDescriptorSet> materialSets =
        vkt::allocateSets(device, materialPool, materialLayout, uint32_t(textures.size()));
    for (size_t i = 0; i < textures.size(); ++i)
        vkt::writeSamplerDescriptor(device, materialSets[i], 0, textures[i].image.view, sampler);
    const VkPushConstantRange pushRange{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                        sizeof(vkt::shared::ModelPush)};
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(device, {frameLayout, materialLayout}, {pushRange});

    //> pipelines
    vkt::PipelineCache cache(app.device);
    const vkt::Pipeline pipeline = [&] { // the modules live only while the pipeline is made (chapter 06)
        const vkt::ShaderModule vertex = vkt::createShaderModule(device, vertexCode);
        const vkt::ShaderModule fragment = vkt::createShaderModule(device, fragmentCode);
        vkt::GraphicsPipelineDesc desc =
            vkt::meshPipelineDesc(vertex, fragment, vertexCode, fragmentCode, layout, pass);
        desc.depthStencil = vkt::depthState(depthMode); // the field chapter 06 left for this chapter
        return vkt::createGraphicsPipeline(device, cache.handle, desc);
    }();
    //< pipelines

    // The model's buffers are uploaded once; the quads change every frame, so each frame in
    // flight has a host-visible vertex buffer of its own.
    vkt::GpuMesh gpuModel;
    if (!quads) gpuModel = vkt::uploadMesh(submitter, model.mesh.vertices, model.mesh.indices);
    std::vector<vkt::Buffer> quadVertices;
    for (uint32_t i = 0; quads && i < vkt::kFramesInFlight; ++i)
        quadVertices.push_back(
            vkt::createBuffer(app.device, 12 * sizeof(vkt::Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                              VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT));

    // One frame: clear colour and depth, then either the model (one draw per material) or the
    // quads written this frame, nearest first, so that only the depth test can hide the far one.
    auto record = [&](const vkt::Frame& frame, const vkt::shared::FrameUniforms& transforms,
                      const std::vector<vkt::Vertex>& quadList) {
        std::memcpy(uniforms[frame.slot].mapped, &transforms, sizeof transforms);
        loop.beginPass(frame, "depth pass");
        pass.begin(loop, frame.cmd, frame.imageIndex, {frame.image, frame.view}, frame.extent,
                   {{.color = kBackground}, {.depthStencil = {depthMode.clearValue(), 0}}});
        vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkt::setViewportAndScissor(frame.cmd, frame.extent);
        vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &frameSets[frame.slot], 0,
                                nullptr);
        if (quads) {
            const VkDeviceSize offset = 0;
            std::memcpy(quadVertices[frame.slot].mapped, quadList.data(), quadList.size() * sizeof(vkt::Vertex));
            const vkt::shared::ModelPush push{.tint = {1, 1, 1, 1}, .exposure = 1.0f, .lighting = 0.0f};
            vkCmdPushConstants(frame.cmd, layout, pushRange.stageFlags, 0, sizeof push, &push);
            vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 1, &materialSets[0], 0,
                                    nullptr);
            vkCmdBindVertexBuffers(frame.cmd, 0, 1, &quadVertices[frame.slot].handle, &offset);
            vkCmdDraw(frame.cmd, static_cast<uint32_t>(quadList.size()), 1, 0, 0);
        } else {
            //> draw-materials
            gpuModel.bind(frame.cmd);
            for (const vkt::Submesh& part : model.mesh.submeshes) {
                const bool single = options.has("--texture");
                const size_t texture = single ? 0 : (part.material >= 0 ? size_t(part.material) : textures.size() - 1);
                const glm::vec3 kd = part.material >= 0 ? model.mesh.materials[part.material].diffuse : glm::vec3(1.0f);
                const vkt::shared::ModelPush push{.tint = {kd, 1}, .exposure = 1.0f, .lighting = 1.0f};
                vkCmdPushConstants(frame.cmd, layout, pushRange.stageFlags, 0, sizeof push, &push);
                vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 1,
                                        &materialSets[texture], 0, nullptr);
                vkCmdDrawIndexed(frame.cmd, part.indexCount, 1, part.firstIndex, 0, 0);
            }
            //< draw-materials
        }
        pass.end(frame.cmd);
        loop.endPass(frame);
        return vkt::renderPassResult(loop.finalLayout());
    };

    auto quadProjection = [&](VkExtent2D e, bool reverse, float zFar) {
        return vkt::shared::FrameUniforms{
            glm::mat4(1), glm::mat4(1),
            vkt::perspectiveDepth(kQuadFovy, float(e.width) / float(e.height), 0.1f, zFar, reverse)};
    };

    const float radius =
        quads ? 1.0f : std::max(glm::length(model.mesh.boundsMax - model.mesh.boundsMin) * 0.5f, 1e-3f);
    const glm::vec3 centre = quads ? glm::vec3(0) : (model.mesh.boundsMin + model.mesh.boundsMax) * 0.5f;
    const float zFar = reverseZ && options.has("--infinite-far") ? 0.0f : radius * 20.0f;
    // --camera-orbit, or a drag in the window, steers the camera around the model's centre
    // (orbit_camera.hpp); until then, and again after R, the camera turns as it always has.
    const float nearest = radius * 0.2f, farthest = radius * 10.0f;
    if (quads && options.has(vkt::kCameraOrbitFlag.name))
        throw vkt::UsageError("--camera-orbit orbits the model, and --demo draws quads fixed to the screen");
    vkt::OrbitCamera orbit(centre, quads ? std::nullopt : vkt::orbitFlag(options, nearest, farthest), nearest,
                           farthest);
    while (const std::optional<vkt::Frame> frame = loop.begin()) {
        if (quads) { // --demo: A at NDC [-0.6,0.2]x[-0.5,0.3], B at [-0.2,0.6]x[-0.3,0.5]; A first
            const bool swapped = demo == "overlap-swapped";
            const double aspect = double(frame->extent.width) / frame->extent.height;
            std::vector<vkt::Vertex> pair;
            addScreenQuad(pair, -0.6, -0.5, 0.2, 0.3, swapped ? 5.0 : 3.0, aspect, kNearColour);
            addScreenQuad(pair, -0.2, -0.3, 0.6, 0.5, swapped ? 3.0 : 5.0, aspect, kFarColour);
            const float demoFar = reverseZ && options.has("--infinite-far") ? 0.0f : 100.0f;
            loop.end(*frame, record(*frame, quadProjection(frame->extent, reverseZ, demoFar), pair));
            continue;
        }
        //> camera
        // Orbit the model's bounding sphere at 2.5 radii, slightly from above.
        const float angle = static_cast<float>(frame->seconds * 0.5);
        const glm::vec3 turning = centre + radius * 2.5f * glm::vec3(std::sin(angle), 0.45f, std::cos(angle));
        orbit.steer(app.window.get(), frame->extent, turning);
        const glm::vec3 eye = orbit.eye().value_or(turning);
        const float aspect = float(frame->extent.width) / float(frame->extent.height);
        const vkt::shared::FrameUniforms transforms{
            glm::mat4(1), glm::lookAt(eye, orbit.centre(), glm::vec3(0, 1, 0)),
            vkt::perspectiveDepth(glm::radians(45.0f), aspect, radius * 0.05f, zFar, reverseZ)};
        //< camera
        loop.end(*frame, record(*frame, transforms, {}));
    }
    app.finish();
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
