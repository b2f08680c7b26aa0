// Chapter 10: one frame's passes (renderer.hpp): the HDR pass, the tone map and the read-backs.
#include "renderer.hpp"

#include "check.hpp"
#include "readback.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include <cstring>

namespace vkt {

namespace {

//> material-push
// A material as the fragment shader reads it, per draw.
shared::PbrPush materialPush(const PbrMaterial& m, const glm::mat4& model) {
    return {.model = model,
            .baseColour = m.baseColour,
            .emissiveMetallic = {m.emissive, m.metallic},
            .material = {m.roughness, m.alphaCutoff, m.normalScale, m.occlusionStrength},
            .flags = {textureBits(m.textures), uint32_t(m.alphaMode), m.doubleSided ? 1u : 0u, 0u}};
}
//< material-push

} // namespace

void PbrRenderer::steer(const Frame& frame) {
    orbit_.steer(app_.window.get(), frame.extent, scene_.camera.position);
}

shared::PbrFrame PbrRenderer::camera(VkExtent2D extent) const {
    const float aspect = float(extent.width) / float(extent.height);
    const Camera& cam = scene_.camera;
    // The scene's camera as it is, until the orbit camera is steered (or started by --camera-orbit).
    const std::optional<glm::vec3> steered = orbit_.eye();
    const glm::vec3 eye = steered.value_or(cam.position);
    return {.view = steered ? glm::lookAt(eye, orbit_.centre(), glm::vec3(0, 1, 0))
                            : glm::lookAt(cam.position, cam.target, cam.up),
            .projection = perspectiveDepth(cam.fovY, aspect, cam.nearPlane, cam.farPlane, kPbrDepth.reverseZ),
            .cameraPosition = {eye, 1.0f},
            .ambient = {scene_.ambient, 0.0f},
            .environment = {radiance_ ? 1.0f : 0.0f, float(ibl_.levels), hdrMax_, 0.0f},
            .counts = {plan_.scene.pointLights, plan_.scene.spotLights, plan_.scene.directionalLights, 0u}};
}

//> record-frame
ImageState PbrRenderer::record(const Frame& frame, const Hook& insideHdrPass) {
    recordHdrPass(frame, insideHdrPass);
    recordTonemapPass(frame);
    recordFloatReadback(frame);
    return renderPassResult(loop_.finalLayout());
}
//< record-frame

void PbrRenderer::recordHdrPass(const Frame& frame, const Hook& inside) {
    const shared::PbrFrame frameData = camera(frame.extent);
    std::memcpy(uniforms_[frame.slot].mapped, &frameData, sizeof frameData);
    loop_.beginPass(frame, "pbr pass");
    // --count-fragments: how many times the fragment shader ran, which sample shading multiplies
    // by the samples per pixel. A query is reset outside a render pass before it is begun again.
    const VkQueryPool invocations = fragmentQueries_.empty() ? VK_NULL_HANDLE : fragmentQueries_[frame.slot].handle;
    if (invocations) {
        vkCmdResetQueryPool(frame.cmd, invocations, 0, 1);
        vkCmdBeginQuery(frame.cmd, invocations, 0, 0);
        lastQuerySlot_ = frame.slot;
    }
    // A "color" background is the clear colour (linear radiance, exposed with the scene).
    const glm::vec3 b = scene_.backgroundColour;
    const VkClearValue colour{.color = {{b.r, b.g, b.b, 1}}};
    hdr_->begin(loop_, frame.cmd, frame.imageIndex, {frame.image, frame.view}, frame.extent,
                msaa_ > 1
                    ? std::initializer_list<VkClearValue>{colour, {}, {.depthStencil = {kPbrDepth.clearValue(), 0}}}
                    : std::initializer_list<VkClearValue>{colour, {.depthStencil = {kPbrDepth.clearValue(), 0}}});
    setViewportAndScissor(frame.cmd, frame.extent);
    VkPipeline bound = VK_NULL_HANDLE;
    int boundMesh = -1;
    // The environment behind the scene, after the opaque draws (where they cover the screen the
    // depth test then skips it) and before the blended ones (which must blend over it).
    bool background = backgroundPipeline_.handle != VK_NULL_HANDLE;
    //> draw-loop
    for (const Draw& draw : draws_) {
        if (background && scene_.materials[size_t(draw.material)].alphaMode == AlphaMode::Blend) {
            recordBackground(frame, frameData);
            background = false;
            bound = VK_NULL_HANDLE; // it bound a pipeline and a set of its own
        }
        const SceneObject& object = scene_.objects[draw.object];
        if (object.mesh != boundMesh) meshes_[size_t(boundMesh = object.mesh)].bind(frame.cmd);
        const Built& built = *draw.built;
        if (built.pipeline.handle != bound) {
            vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = built.pipeline.handle);
            vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, built.layout.handle, 0, 1,
                                    &frameSets_[frame.slot], 0, nullptr);
        }
        const shared::PbrPush push = materialPush(scene_.materials[size_t(draw.material)], object.transform);
        vkCmdPushConstants(frame.cmd, built.layout.handle, pushRange_.stageFlags, 0, sizeof push, &push);
        if (materialSets_[size_t(draw.material)] != VK_NULL_HANDLE)
            vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, built.layout.handle, 1, 1,
                                    &materialSets_[size_t(draw.material)], 0, nullptr);
        vkCmdDrawIndexed(frame.cmd, draw.part->indexCount, 1, draw.part->firstIndex, 0, 0);
    }
    //< draw-loop
    if (background) recordBackground(frame, frameData);
    if (inside) inside({frame.cmd, samples_, frameData, frame.extent});
    hdr_->end(frame.cmd);
    if (invocations) vkCmdEndQuery(frame.cmd, invocations, 0);
    loop_.endPass(frame);
}

//> record-background
void PbrRenderer::recordBackground(const Frame& frame, const shared::PbrFrame& camera) {
    // The world-space ray through each corner of the screen-filling triangle: the point under the
    // corner on the near plane (depth 1 in reverse-Z), from the inverse projection, turned from
    // view space into the world by the inverse of the view's rotation (its transpose).
    shared::BackgroundPush push{.limits = {hdrMax_, 0.0f, 0.0f, 0.0f}};
    const glm::mat4 unproject = glm::inverse(camera.projection);
    const glm::mat3 toWorld = glm::transpose(glm::mat3(camera.view));
    const glm::vec2 corners[3] = {{-1, -1}, {3, -1}, {-1, 3}}; // background.vert's, as fullscreen.vert's
    for (int i = 0; i < 3; ++i) {
        const glm::vec4 p = unproject * glm::vec4(corners[i], 1.0f, 1.0f);
        push.rays[i] = glm::vec4(toWorld * (glm::vec3(p) / p.w), 0.0f);
    }
    vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backgroundPipeline_);
    vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backgroundLayout_, 0, 1, &backgroundSet_, 0,
                            nullptr);
    vkCmdPushConstants(frame.cmd, backgroundLayout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof push, &push);
    vkCmdDraw(frame.cmd, 3, 1, 0, 0);
}
//< record-background

//> tonemap-pass
void PbrRenderer::recordTonemapPass(const Frame& frame) {
    loop_.beginPass(frame, "tone-map pass");
    tonemap_->begin(loop_, frame.cmd, frame.imageIndex, {frame.image, frame.view}, frame.extent,
                    {{.color = {{0, 0, 0, 1}}}});
    vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tonemapPipeline_);
    setViewportAndScissor(frame.cmd, frame.extent);
    vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tonemapLayout_, 0, 1, &tonemapSet_, 0, nullptr);
    const bool unorm = loop_.format() == VK_FORMAT_B8G8R8A8_UNORM || loop_.format() == VK_FORMAT_R8G8B8A8_UNORM;
    const shared::TonemapPush tonePush{scene_.exposure, unorm ? 1u : 0u, 0.0f, 0.0f};
    vkCmdPushConstants(frame.cmd, tonemapLayout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof tonePush, &tonePush);
    vkCmdDraw(frame.cmd, 3, 1, 0, 0);
    tonemap_->end(frame.cmd);
    loop_.endPass(frame);
}
//< tonemap-pass

// --output-float: the HDR image as rendered, before exposure and tone mapping.
void PbrRenderer::recordFloatReadback(const Frame& frame) {
    if (app_.options.outputFloat.empty() || !frame.readBack) return;
    recordReadback(
        app_.device, frame.cmd, hdrImage_.handle,
        {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE},
        frame.extent, texelBytes_, floatReadback_[frame.slot]);
    floatExtent_[frame.slot] = frame.extent;
    lastFloatSlot_ = frame.slot;
}

// After the loop: the last frame's fragment shader invocations in the HDR pass (--count-fragments).
std::optional<uint64_t> PbrRenderer::fragmentInvocations() {
    if (!lastQuerySlot_) return std::nullopt;
    loop_.waitIdle();
    uint64_t count = 0;
    VK_CHECK(vkGetQueryPoolResults(device_, fragmentQueries_[*lastQuerySlot_].handle, 0, 1, sizeof count, &count,
                                   sizeof count, VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    return count;
}

// The HDR read-back as linear RGB floats.
std::vector<OutputFile> PbrRenderer::outputs() {
    if (!lastFloatSlot_) return {};
    loop_.waitIdle();
    const Buffer& buffer = floatReadback_[*lastFloatSlot_];
    buffer.invalidate();
    const VkExtent2D e = floatExtent_[*lastFloatSlot_];
    FloatImage linear{e.width, e.height, std::vector<float>(size_t(e.width) * e.height * 3)};
    for (size_t i = 0; i < size_t(e.width) * e.height; ++i)
        for (size_t c = 0; c < 3; ++c)
            linear.rgb[i * 3 + c] = texelBytes_ == 16
                                        ? static_cast<const float*>(buffer.mapped)[i * 4 + c]
                                        : glm::unpackHalf1x16(static_cast<const uint16_t*>(buffer.mapped)[i * 4 + c]);
    return {{app_.options.outputFloat, encodePfm(linear.width, linear.height, linear.rgb)}};
}

} // namespace vkt
