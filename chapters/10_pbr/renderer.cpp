// Chapter 10: the renderer's setup (renderer.hpp): the targets, the two passes, the environment
// light, the samplers and the descriptors. Its pipelines are built in pipelines.cpp, a frame's
// passes recorded in passes.cpp, and the command line read in settings.cpp. It is an object so
// that chapter 11 can draw its particles inside the same HDR pass.
#include "renderer.hpp"

#include "app.hpp"
#include "check.hpp"
#include "multisample.hpp"
#include "vk_text.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace vkt {

namespace {

//> gpu-lights
shared::GpuLight gpuLight(const Light& l) {
    const float cosOuter = std::cos(l.outerAngle), cosInner = std::cos(l.innerAngle);
    return {.position = {l.position, float(int(l.type))},
            .direction = {l.direction, 0.0f},
            .emission = {l.colour * l.intensity, 0.0f},
            .cone = {cosOuter, 1.0f / std::max(cosInner - cosOuter, 1e-4f), 0.0f, 0.0f}};
}
//< gpu-lights

FloatImage environmentRadiance(const Environment& env) {
    FloatImage image =
        env.image.empty() ? FloatImage{1, 1, {env.colour.r, env.colour.g, env.colour.b}} : loadRadianceHdr(env.image);
    // At most 1e38 a channel: a valid image (RGBE's largest value is 1.7e38) times an intensity
    // can overflow, and the shading adds two terms of the environment, which must stay finite.
    for (float& v : image.rgb) v = std::min(v * env.intensity, 1e38f);
    return image;
}

// The orbit camera around the scene camera's target, from a twentieth of the camera's distance to
// it to twenty times that (within half the far plane).
OrbitCamera sceneOrbit(const Camera& cam, const Options& options) {
    const float nearest = std::max(glm::length(cam.position - cam.target), 1e-3f) * 0.05f;
    const float farthest = std::max(std::min(nearest * 400.0f, cam.farPlane * 0.5f), nearest);
    return OrbitCamera(cam.target, orbitFlag(options, nearest, farthest), nearest, farthest);
}

} // namespace

PbrRenderer::PbrRenderer(RenderApp& app, Scene& scene, const PbrSettings& settings, const std::string& shaderDir)
    : app_(app), loop_(app.loop), device_(app.device.handle), submitter_(app.device), scene_(scene),
      settings_(settings), shaderDir_(shaderDir), orbit_(sceneOrbit(scene.camera, app.options)), cache_(app.device) {
    // Triangles without a material (a glTF primitive may have none) use glTF's default material.
    defaultMaterial_ = int(scene_.materials.size());
    scene_.materials.push_back(PbrMaterial{.name = "default"});
    vertexCode_ = loadSpirv(shaderDir_ + "/pbr.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    fragmentCode_ = loadSpirv(shaderDir_ + "/" + pbrFragmentFile(settings_), VK_SHADER_STAGE_FRAGMENT_BIT);
    fullscreenCode_ = loadSpirv(shaderDir_ + "/fullscreen.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    tonemapCode_ = loadSpirv(shaderDir_ + "/tonemap.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);
    if (scene_.environmentBackground) { // only a scene that draws its environment loads these
        backgroundVertexCode_ = loadSpirv(shaderDir_ + "/background.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
        backgroundFragmentCode_ = loadSpirv(shaderDir_ + "/background.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);
    }
    if (scene_.environment) radiance_ = environmentRadiance(*scene_.environment);

    // The preset's sample count, or the largest the device offers below it; --msaa exactly, or an error.
    const VkPhysicalDeviceLimits& limits = app.device.info.limits;
    msaa_ = settings_.msaaExact ? settings_.msaa : offeredSamples(settings_.msaa);
    if (settings_.halfShading && !app.device.has(Feature::ShaderFloat16))
        throw Error("--shading-precision fp16: " + app.device.info.name + " does not offer the shaderFloat16 feature");
    if (settings_.sampleInputs && msaa_ == 1) throw UsageError("--sample-inputs needs --msaa (or a preset) above 1");
    if (settings_.sampleInputs && !app.device.has(Feature::SampleRateShading))
        throw Error("--sample-inputs: " + app.device.info.name + " does not offer the sampleRateShading feature");
    if (settings_.sampleShading && msaa_ == 1) throw UsageError("--sample-shading needs --msaa (or a preset) above 1");
    if (settings_.sampleShading && !app.device.has(Feature::SampleRateShading))
        throw Error("--sample-shading: " + app.device.info.name + " does not offer the sampleRateShading feature");
    if (settings_.countFragments) {
        if (!app.device.has(Feature::PipelineStatisticsQuery))
            throw Error("--count-fragments: " + app.device.info.name +
                        " does not offer the pipelineStatisticsQuery feature");
        for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) {
            const VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                             .queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS,
                                             .queryCount = 1,
                                             .pipelineStatistics =
                                                 VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT};
            fragmentQueries_.emplace_back(device_);
            VK_CHECK(vkCreateQueryPool(device_, &info, nullptr, &fragmentQueries_.back().handle));
        }
    }
    samples_ = static_cast<VkSampleCountFlagBits>(msaa_);
    if ((msaa_ & (msaa_ - 1)) != 0 || (offeredCounts() & samples_) == 0)
        throw UsageError("--msaa " + std::to_string(msaa_) + ": " + app.device.info.name + " offers " +
                         sampleCountsString(limits.framebufferColorSampleCounts) + " samples");
    plan_ = makePlan(scene_, msaa_);

    createEnvironment();

    depthFormat_ = chooseDepthFormat(app.device);
    createHdrPass();
    tonemap_.emplace(device_, colourPass(loop_.format(), loop_.finalLayout()), settings_.dynamicRendering);

    // Samplers: one for material textures (trilinear, anisotropic where offered), one for the
    // environment maps (u wraps around, v clamps at the poles), one nearest for the HDR image.
    white_ = createTexture(submitter_, {1, 1, {255, 255, 255, 255}}, {.srgb = false});
    flatNormal_ = createTexture(submitter_, {1, 1, {128, 128, 255, 255}}, {.srgb = false});
    for (const PbrMaterial& m : scene_.materials) {
        const MaterialTextures& t = m.textures;
        for (const auto& [index, srgb] :
             {std::pair(t.baseColour, true), std::pair(t.metallicRoughness, false), std::pair(t.normal, false),
              std::pair(t.occlusion, false), std::pair(t.emissive, true)})
            if (index >= 0) textureFor(index, srgb);
    }
    materialSampler_ = createSampler(app.device, {.anisotropy = limits.maxSamplerAnisotropy, .mipLevels = maxLevels_});
    environmentSampler_ =
        createSampler(app.device, {.mipLevels = ibl_.levels, .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});
    lutSampler_ = createSampler(app.device, {.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                             .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});
    hdrSampler_ = createSampler(app.device, {.filter = VK_FILTER_NEAREST,
                                             .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                             .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});

    createDescriptors();
    createPipelines();

    for (const PbrMesh& m : scene_.meshes)
        meshes_.push_back(
            {uploadBuffer(submitter_, m.vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                          VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT),
             uploadBuffer(submitter_, m.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,
                          VK_ACCESS_2_INDEX_READ_BIT),
             uint32_t(m.indices.size()), VK_INDEX_TYPE_UINT32});
    floatReadback_.resize(kFramesInFlight);
    floatExtent_.resize(kFramesInFlight);
}

// The environment light's maps, for settings_.ibl: made in the constructor, and again when the
// quality knob changes the sample counts (turnKnobs).
void PbrRenderer::createEnvironment() {
    //> ibl
    // The environment light's maps are computed here, before any frame (and again only for the
    // quality knob). A scene without one builds none of it (its variants have no such
    // bindings); only the uber shader needs black 1x1 stand-ins.
    ibl_ = radiance_        ? buildIbl(submitter_, *radiance_, settings_.ibl, shaderDir_)
           : settings_.uber ? placeholderIbl(submitter_) // the uber shader's layout has the bindings anyway
                            : Ibl{};
    if (radiance_)
        std::printf("environment light: %ux%u, maps built in %.1f ms; GPU ms: irradiance %.3f (%u samples), "
                    "BRDF table %.3f (%u), prefiltered %.3f (%u)\n",
                    radiance_->width, radiance_->height, ibl_.buildMs, ibl_.irradianceMs,
                    settings_.ibl.irradianceSamples, ibl_.tableMs, settings_.ibl.lutSamples, ibl_.prefilterMs,
                    settings_.ibl.prefilterSamples);
    //< ibl
}

VkSampleCountFlags PbrRenderer::offeredCounts() const {
    const VkPhysicalDeviceLimits& limits = app_.device.info.limits;
    return limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
}

// The largest sample count the device offers up to `asked` (1 at least): a preset's count.
uint32_t PbrRenderer::offeredSamples(uint32_t asked) const {
    for (uint32_t n = asked; n > 1; n /= 2)
        if (offeredCounts() & n) return n;
    return 1;
}

// The HDR pass and the images it renders into, for the format settings_.hdr and the sample
// count msaa_: made in the constructor, and again when the MSAA or quality knob changes them
// (turnKnobs).
void PbrRenderer::createHdrPass() {
    texelBytes_ = settings_.hdr == VK_FORMAT_R16G16B16A16_SFLOAT ? 8 : 16;
    hdrMax_ = texelBytes_ == 8 ? 65504.0f : 3.0e38f; // the largest finite half, or nearly float's
    //> hdr-pass
    // Pass 1 renders into the HDR image and leaves it for the tone-map pass to sample. All frames
    // in flight share that image (and the depth and multisampled ones): this frame's writes wait
    // for the previous frame's tone-map reads (write-after-read: FRAGMENT_SHADER, added to the
    // incoming dependency) and float read-back (a transfer, which chapter 04's already covers).
    RenderPassDesc hdrDesc = colourPass(settings_.hdr, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    hdrDesc.attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    hdrDesc.in.srcStages |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    hdrDesc.out = {.srcStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   .dstStages = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   .srcAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                   .dstAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    if (msaa_ > 1) addMultisampling(hdrDesc, samples_); // attachment 0 multisampled, 1 the HDR image
    addDepth(hdrDesc, depthFormat_);
    //< hdr-pass
    //> targets
    // The HDR image, the multisampled colour and the depth follow the display's size: recreated
    // with the swapchain, and the tone-map pass's descriptor pointed at the new HDR image (the
    // frame loop has waited for the GPU before a recreation, so no frame uses the old one).
    hdr_.emplace(
        device_, hdrDesc, settings_.dynamicRendering,
        [this](VkExtent2D extent) {
            hdrImage_ = createImage2D(app_.device, extent, settings_.hdr,
                                      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
            if (msaa_ > 1)
                msaaImage_ = createImage2D(
                    app_.device, extent, settings_.hdr,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples_);
            depthImage_ = createDepthImage(app_.device, extent, depthFormat_, samples_);
            writeSamplerDescriptor(device_, tonemapSet_, 0, hdrImage_.view, hdrSampler_);
        },
        [this](PassImage) { // the HDR pass renders into its own images, not the frame's
            const PassImage hdr{hdrImage_.handle, hdrImage_.view}, depth{depthImage_.handle, depthImage_.view};
            return msaa_ > 1 ? std::vector<PassImage>{{msaaImage_.handle, msaaImage_.view}, hdr, depth}
                             : std::vector<PassImage>{hdr, depth};
        });
    //< targets
}

const Texture& PbrRenderer::textureFor(int image, bool srgb) {
    auto it = textures_.find({image, srgb});
    if (it == textures_.end()) {
        it = textures_
                 .emplace(std::pair(image, srgb),
                          createTexture(submitter_, scene_.images[size_t(image)].pixels, {.srgb = srgb}))
                 .first;
        maxLevels_ = std::max(maxLevels_, it->second.image.mipLevels);
    }
    return it->second;
}

// The texture bindings a material's set holds: its own, or all five for the uber shader.
uint32_t PbrRenderer::materialTextureBits(const PbrMaterial& m) const {
    return settings_.uber ? 31u : textureBits(m.textures);
}

void PbrRenderer::createDescriptors() {
    //> descriptors
    // Set 0 (per frame in flight): the frame's uniforms, the lights, the environment maps; set 1
    // (per material): its textures. A specialized variant's layouts hold only the bindings its
    // shader reads (effects.cpp); the uber shader's hold all, with 1x1 stand-ins for what is absent.
    frameBindings_ = frameBindings(plan_.scene, settings_.uber, settings_.shading);
    frameLayout_ = createSetLayout(device_, frameBindings_);
    framePool_ = createPoolFor(device_, frameBindings_, kFramesInFlight);
    uniforms_ = createUniformBuffers(app_.device, sizeof(shared::PbrFrame), kFramesInFlight);
    std::vector<shared::GpuLight> lightData;
    for (const LightType type : {LightType::Point, LightType::Spot, LightType::Directional})
        for (const Light& l : scene_.lights) // sorted by type, as the shader's loops expect
            if (l.type == type) lightData.push_back(gpuLight(l));
    if (lightData.empty()) lightData.push_back({}); // a buffer cannot be empty; the counts say 0
    lights_ = uploadBuffer(submitter_, lightData, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    frameSets_ = allocateSets(device_, framePool_, frameLayout_, kFramesInFlight);
    writeFrameSets();
    // One set layout per combination of textures that materials have (uber: one for all).
    const uint32_t materialCount = uint32_t(scene_.materials.size()); // at least the default
    materialPool_ = createPoolFor(device_, materialBindings(0, true), materialCount);
    materialSets_.assign(materialCount, VK_NULL_HANDLE);
    for (size_t i = 0; i < scene_.materials.size(); ++i) {
        const uint32_t bits = materialTextureBits(scene_.materials[i]);
        const std::vector<VkDescriptorSetLayoutBinding> bindings = materialBindings(bits, settings_.uber);
        auto it = materialLayouts_.find(bits);
        if (it == materialLayouts_.end()) it = materialLayouts_.emplace(bits, createSetLayout(device_, bindings)).first;
        if (bindings.empty()) continue; // nothing to bind: the variant reads no texture
        materialSets_[i] = allocateSets(device_, materialPool_, it->second.handle, 1)[0];
        const MaterialTextures& t = scene_.materials[i].textures;
        auto view = [&](int index, bool srgb, const Texture& fallback) -> VkImageView {
            return index >= 0 ? textureFor(index, srgb).image.view : fallback.image.view;
        };
        const VkImageView views[5] = {view(t.baseColour, true, white_), view(t.metallicRoughness, false, white_),
                                      view(t.normal, false, flatNormal_), view(t.occlusion, false, white_),
                                      view(t.emissive, true, white_)};
        for (const VkDescriptorSetLayoutBinding& b : bindings)
            writeSamplerDescriptor(device_, materialSets_[i], b.binding, views[b.binding], materialSampler_);
    }
    //< descriptors
}

// What each frame's set holds: the uniforms, the lights and the environment maps (written again
// when the quality knob rebuilds the maps).
void PbrRenderer::writeFrameSets() {
    for (uint32_t i = 0; i < kFramesInFlight; ++i)
        for (const VkDescriptorSetLayoutBinding& b : frameBindings_) {
            if (b.binding == 0) writeUniformDescriptor(device_, frameSets_[i], 0, uniforms_[i]);
            if (b.binding == 1)
                writeBufferDescriptor(device_, frameSets_[i], 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lights_.handle);
            if (b.binding == 2)
                writeSamplerDescriptor(device_, frameSets_[i], 2, ibl_.irradiance.view, environmentSampler_);
            if (b.binding == 3)
                writeSamplerDescriptor(device_, frameSets_[i], 3, ibl_.prefiltered.view, environmentSampler_);
            if (b.binding == 4) writeSamplerDescriptor(device_, frameSets_[i], 4, ibl_.brdfLut.view, lutSampler_);
        }
}

PbrRenderer::~PbrRenderer() {
    loop_.waitIdle(); // nothing this renderer made may be in use when it goes, on every path out
}

} // namespace vkt
