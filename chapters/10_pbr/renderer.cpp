// Chapter 10: the renderer (renderer.hpp). Everything here was chapter 10's main.cpp; it is an
// object so that chapter 11 can draw its particles inside the same HDR pass.
#include "renderer.hpp"

#include "app.hpp"
#include "error.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace vkt {

std::vector<ExtraFlag> pbrFlags() {
    return {
        {"--model", "FILE", "an .obj, .gltf or .glb model alone, in the default scene's light"},
        {"--msaa", "N", "samples per pixel of the HDR target (1, or what the device offers)"},
        {"--sample-shading", "", "with --msaa: run the fragment shader for every sample, not once per pixel"},
        {"--count-fragments", "", "count the HDR pass's fragment shader invocations (a pipeline statistics query)"},
        {"--hdr-format", "rgba16f|rgba32f", "the HDR colour target (default rgba16f)"},
        {"--tonemap", "none|reinhard|aces|aces-fitted|aces-reference|neutral", "override the scene's tone map"},
        {"--exposure", "X", "override the scene's exposure"},
        {"--show", "shaded|base|normal|material|diffuse|specular|D|G|F",
         "output one input or term of the shading instead of the colour"},
        {"--brdf", "ours|guide", "guide: the guide's unguarded shading functions, to see what the guards prevent"},
        {"--geometry", "schlick-ggx|smith-ggx|height-correlated",
         "the masking-shadowing term: Schlick's approximation (default) or Smith's GGX, separable or "
         "height-correlated"},
        {"--fresnel", "schlick|exact", "Schlick's approximation (default) or the Fresnel equations"},
        {"--quality", "low|medium|high|reference",
         "MSAA, HDR format and environment sample counts together (docs/accuracy-cost.md)"},
        {"--uber", "", "one general shader for every draw, each feature switched by uniforms (for comparison)"},
        {"--shading-precision", "fp32|fp16", "evaluate the lights' BRDF in float or in float16_t (shaderFloat16)"},
        {"--precise", "", "sum the lights without fused multiply-adds (GLSL precise)"},
        {"--sample-inputs", "", "with --msaa: interpolate the shader's inputs at each sample (GLSL sample in)"},
        {"--max-lights", "N", "keep the N lights that contribute most at the scene's centre"},
        {"--irradiance-samples", "N", "environment light: samples per irradiance texel"},
        {"--prefilter-samples", "N", "environment light: samples per prefiltered texel"},
        {"--lut-samples", "N", "environment light: samples per BRDF-table texel"},
        kShaderDirFlag,
    };
}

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

//> gpu-lights
shared::GpuLight gpuLight(const Light& l) {
    const float cosOuter = std::cos(l.outerAngle), cosInner = std::cos(l.innerAngle);
    return {.position = {l.position, float(int(l.type))},
            .direction = {l.direction, 0.0f},
            .radiance = {l.colour * l.intensity, 0.0f},
            .cone = {cosOuter, 1.0f / std::max(cosInner - cosOuter, 1e-4f), 0.0f, 0.0f}};
}
//< gpu-lights

//> debug-views
uint32_t debugView(const Options& options) {
    const std::string name = options.value("--show", "shaded");
    const char* names[] = {"shaded", "base", "normal", "material", "diffuse", "specular", "D", "G", "F"};
    for (uint32_t i = 0; i < std::size(names); ++i)
        if (name == names[i]) return i;
    throw UsageError("--show expects shaded, base, normal, material, diffuse, specular, D, G or F, got '" + name + "'");
}
//< debug-views

//> quality
// --quality: each preset a point chosen from the error-against-time fronts that
// bench/accuracy_cost.py measures (docs/accuracy-cost.md); a flag given explicitly overrides its
// preset's value. Without --quality the chapter runs "medium".
struct Quality {
    const char* name;
    uint32_t msaa; // the largest count the device offers up to this
    VkFormat hdr;
    uint32_t irradianceSamples, prefilterSamples, lutSamples;
};
constexpr Quality kQualities[] = {
    {"low", 1, VK_FORMAT_R16G16B16A16_SFLOAT, 16, 64, 64},
    {"medium", 1, VK_FORMAT_R16G16B16A16_SFLOAT, 64, 256, 256},
    {"high", 4, VK_FORMAT_R16G16B16A16_SFLOAT, 256, 256, 256},
    {"reference", 64, VK_FORMAT_R32G32B32A32_SFLOAT, 1024, 1024, 1024},
};

const Quality& quality(const Options& options) {
    const std::string name = options.value("--quality", "medium");
    for (const Quality& q : kQualities)
        if (name == q.name) return q;
    throw UsageError("--quality expects low, medium, high or reference, got '" + name + "'");
}
//< quality

VkFormat hdrFormat(const Options& options, VkFormat preset) {
    if (!options.has("--hdr-format")) return preset;
    const std::string name = options.value("--hdr-format", "");
    if (name == "rgba16f") return VK_FORMAT_R16G16B16A16_SFLOAT;
    if (name == "rgba32f") return VK_FORMAT_R32G32B32A32_SFLOAT;
    throw UsageError("--hdr-format expects rgba16f or rgba32f, got '" + name + "'");
}

HdrImage environmentRadiance(const Environment& env) {
    HdrImage image =
        env.image.empty() ? HdrImage{1, 1, {env.colour.r, env.colour.g, env.colour.b}} : loadRadianceHdr(env.image);
    for (float& v : image.rgb) v *= env.intensity;
    return image;
}

// The drawing order: opaque and masked first, then blended back to front (they do not write depth).
// An object is blended when any of its draws is, as the plan says.
std::vector<size_t> drawOrder(const Scene& scene, const Plan& plan) {
    std::vector<size_t> order(scene.objects.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto blended = [&](size_t i) {
        return std::any_of(plan.variantOf[i].begin(), plan.variantOf[i].end(),
                           [&](uint32_t v) { return plan.variants[v].features.alpha == AlphaMode::Blend; });
    };
    auto distance = [&](size_t i) {
        return glm::length(glm::vec3(scene.objects[i].transform[3]) - scene.camera.position);
    };
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (blended(a) != blended(b)) return !blended(a);
        return blended(a) && distance(a) > distance(b);
    });
    return order;
}

} // namespace

void keepStrongestLights(Scene& scene, uint32_t n) {
    if (scene.lights.size() <= n) return;
    glm::vec3 centre(0.0f);
    for (const SceneObject& o : scene.objects) centre += glm::vec3(o.transform[3]);
    if (!scene.objects.empty()) centre /= float(scene.objects.size());
    std::vector<std::pair<float, size_t>> ranked;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const float d = std::max(glm::length(l.position - centre), 0.01f);
        const float colour = glm::dot(l.colour, glm::vec3(0.2126f, 0.7152f, 0.0722f));
        ranked.push_back({colour * l.intensity / (l.type == LightType::Directional ? 1.0f : d * d), i});
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    ranked.resize(n); // the strongest, back in the scene's order
    std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    std::vector<Light> kept;
    for (const auto& r : ranked) kept.push_back(scene.lights[r.second]);
    scene.lights = std::move(kept);
}

PbrSettings pbrSettings(const Options& options) {
    PbrSettings s;
    const Quality& preset = quality(options);
    s.hdr = hdrFormat(options, preset.hdr);
    s.shading.view = debugView(options);
    const std::string brdf = options.value("--brdf", "ours");
    if (brdf != "ours" && brdf != "guide") throw UsageError("--brdf expects ours or guide, got '" + brdf + "'");
    s.shading.guideBrdf = brdf == "guide";
    const std::string geometry = options.value("--geometry", "schlick-ggx");
    const char* geometries[] = {"schlick-ggx", "smith-ggx", "height-correlated"};
    s.shading.geometry =
        uint32_t(std::find(std::begin(geometries), std::end(geometries), geometry) - std::begin(geometries));
    if (s.shading.geometry == 3)
        throw UsageError("--geometry expects schlick-ggx, smith-ggx or height-correlated, got '" + geometry + "'");
    const std::string fresnel = options.value("--fresnel", "schlick");
    if (fresnel != "schlick" && fresnel != "exact")
        throw UsageError("--fresnel expects schlick or exact, got '" + fresnel + "'");
    s.shading.fresnel = fresnel == "exact" ? 1u : 0u;
    s.msaaExact = options.has("--msaa");
    s.msaa = options.uintValue("--msaa", preset.msaa, 1, 64);
    s.sampleShading = options.has("--sample-shading");
    s.countFragments = options.has("--count-fragments");
    s.uber = options.has("--uber");
    const std::string precision = options.value("--shading-precision", "fp32");
    if (precision != "fp32" && precision != "fp16")
        throw UsageError("--shading-precision expects fp32 or fp16, got '" + precision + "'");
    s.halfShading = precision == "fp16";
    s.precise = options.has("--precise");
    s.sampleInputs = options.has("--sample-inputs");
    s.ibl.irradianceSamples = options.uintValue("--irradiance-samples", preset.irradianceSamples, 1, 1u << 16);
    s.ibl.prefilterSamples = options.uintValue("--prefilter-samples", preset.prefilterSamples, 1, 1u << 16);
    s.ibl.lutSamples = options.uintValue("--lut-samples", preset.lutSamples, 1, 1u << 16);
    return s;
}

Scene loadPbrScene(const Options& options, const SceneExtension* extension, const std::string& defaultScene) {
    const std::string pbrDefault = buildDirectory() + "/assets/scenes/default.json";
    if (!options.scene.empty() && options.has("--model")) throw UsageError("--scene and --model exclude each other");
    Scene scene = options.has("--model") ? modelScene(pbrDefault, options.value("--model", ""))
                                         : loadScene(!options.scene.empty() ? options.scene
                                                     : defaultScene.empty() ? pbrDefault
                                                                            : defaultScene,
                                                     extension);
    if (options.has("--tonemap")) scene.toneMap = parseToneMap(options.value("--tonemap", ""));
    if (options.has("--exposure")) {
        const std::optional<double> x = parseDouble(options.value("--exposure", ""));
        if (!x || !(*x >= 1e-6 && *x <= 1e6)) throw UsageError("--exposure expects a number from 1e-6 to 1e6");
        scene.exposure = float(*x);
    }
    if (options.has("--max-lights")) keepStrongestLights(scene, options.uintValue("--max-lights", 0, 0, 1u << 20));
    return scene;
}

std::string pbrFragmentFile(const PbrSettings& settings) {
    return std::string("pbr") + (settings.halfShading ? "_half" : "") + (settings.precise ? "_precise" : "") +
           (settings.sampleInputs ? "_sample" : "") + ".frag.spv";
}

std::string pbrPlanReport(const Scene& scene, const PbrSettings& settings, const std::string& shaderDir) {
    const SpirvShader fragment = loadSpirv(shaderDir + "/" + pbrFragmentFile(settings), VK_SHADER_STAGE_FRAGMENT_BIT);
    return planReport(makePlan(scene, settings.msaa), fragment.words, settings.shading);
}

std::string sceneSummary(const Scene& scene) {
    size_t triangles = 0;
    for (const PbrMesh& m : scene.meshes) triangles += m.indices.size() / 3;
    return "scene " + scene.file + ": " + std::to_string(scene.objects.size()) + " objects, " +
           std::to_string(scene.meshes.size()) + " meshes (" + std::to_string(triangles) + " triangles), " +
           std::to_string(scene.materials.size()) + " materials, " + std::to_string(scene.images.size()) + " images, " +
           std::to_string(scene.lights.size()) + " lights, " +
           (scene.environment ? (scene.environment->image.empty() ? "a constant environment" : "an environment image")
                              : "ambient light");
}

PbrRenderer::PbrRenderer(RenderApp& app, Scene& scene, const PbrSettings& settings, const std::string& shaderDir)
    : app_(app), loop_(app.loop), device_(app.device.handle), scene_(scene), settings_(settings), shaderDir_(shaderDir),
      cache_(app.device) {
    // Triangles without a material (a glTF primitive may have none) use glTF's default material.
    defaultMaterial_ = int(scene_.materials.size());
    scene_.materials.push_back(PbrMaterial{.name = "default"});
    vertexCode_ = loadSpirv(shaderDir_ + "/pbr.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    fragmentCode_ = loadSpirv(shaderDir_ + "/" + pbrFragmentFile(settings_), VK_SHADER_STAGE_FRAGMENT_BIT);
    fullscreenCode_ = loadSpirv(shaderDir_ + "/fullscreen.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    tonemapCode_ = loadSpirv(shaderDir_ + "/tonemap.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);
    if (scene_.environment) radiance_ = environmentRadiance(*scene_.environment);

    // The preset's sample count, or the largest the device offers below it; --msaa exactly, or an error.
    const DeviceLimits& limits = app.device.info.limits;
    const VkSampleCountFlags offered = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
    msaa_ = settings_.msaaExact ? settings_.msaa : 1;
    if (!settings_.msaaExact)
        for (uint32_t n = settings_.msaa; n > 1; n /= 2)
            if (offered & n) {
                msaa_ = n;
                break;
            }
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
    if ((msaa_ & (msaa_ - 1)) != 0 || (offered & samples_) == 0)
        throw UsageError("--msaa " + std::to_string(msaa_) + ": " + app.device.info.name + " offers " +
                         sampleCountsString(limits.framebufferColorSampleCounts) + " samples");
    plan_ = makePlan(scene_, msaa_);

    //> ibl
    // The environment light's maps are computed once, here. A scene without one builds none of
    // it (its variants have no such bindings); only the uber shader needs black 1x1 stand-ins.
    ibl_ = radiance_        ? buildIbl(app.device, *radiance_, settings_.ibl, shaderDir_)
           : settings_.uber ? placeholderIbl(app.device) // the uber shader's layout has the bindings anyway
                            : Ibl{};
    if (radiance_)
        std::printf("environment light: %ux%u, maps built in %.1f ms; GPU ms: irradiance %.3f (%u samples), "
                    "BRDF table %.3f (%u), prefiltered %.3f (%u)\n",
                    radiance_->width, radiance_->height, ibl_.buildMs, ibl_.irradianceMs,
                    settings_.ibl.irradianceSamples, ibl_.tableMs, settings_.ibl.lutSamples, ibl_.prefilterMs,
                    settings_.ibl.prefilterSamples);
    //< ibl

    //> hdr-pass
    // Pass 1 renders into the HDR image and leaves it for the tone-map pass to sample. All frames
    // in flight share that image (and the depth and multisampled ones): this frame's writes wait
    // for the previous frame's tone-map reads and float read-back (write-after-read), which the
    // pass's incoming dependency adds to chapter 04's.
    depthFormat_ = chooseDepthFormat(app.device);
    RenderPassDesc hdrDesc = colourPass(settings_.hdr, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    hdrDesc.attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    hdrDesc.in.srcStages |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    hdrDesc.out = {.srcStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   .dstStages = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   .srcAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                   .dstAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    if (msaa_ > 1) addMultisampling(hdrDesc, samples_); // attachment 0 multisampled, 1 the HDR image
    addDepth(hdrDesc, depthFormat_);
    hdrPass_ = createRenderPass(device_, hdrDesc);
    //< hdr-pass
    tonemapPass_ = createRenderPass(device_, colourPass(loop_.format(), loop_.finalLayout()));

    // Samplers: one for material textures (trilinear, anisotropic where offered), one for the
    // environment maps (u wraps around, v clamps at the poles), one nearest for the HDR image.
    white_ = createTexture(app.device, {1, 1, {255, 255, 255, 255}}, {.srgb = false});
    flatNormal_ = createTexture(app.device, {1, 1, {128, 128, 255, 255}}, {.srgb = false});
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
    lutSampler_ = createSampler(app.device, {.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});
    hdrSampler_ =
        createSampler(app.device, {.filter = VK_FILTER_NEAREST, .addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});

    createDescriptors();
    createPipelines();

    //> targets
    // The HDR image, the multisampled colour and the depth follow the display's size: recreated
    // with the swapchain, and the tone-map pass's descriptor pointed at the new HDR image (the
    // frame loop has waited for the GPU before a recreation, so no frame uses the old one).
    hdrFramebuffers_.emplace(
        device_, hdrPass_.handle,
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
        [this](VkImageView) {
            return msaa_ > 1 ? std::vector<VkImageView>{msaaImage_.view, hdrImage_.view, depthImage_.view}
                             : std::vector<VkImageView>{hdrImage_.view, depthImage_.view};
        });
    tonemapFramebuffers_.emplace(device_, tonemapPass_.handle);
    //< targets

    for (const PbrMesh& m : scene_.meshes)
        meshes_.push_back(
            {uploadBuffer(app.device, m.vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                          VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT),
             uploadBuffer(app.device, m.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,
                          VK_ACCESS_2_INDEX_READ_BIT),
             uint32_t(m.indices.size()), VK_INDEX_TYPE_UINT32});
    texelBytes_ = settings_.hdr == VK_FORMAT_R16G16B16A16_SFLOAT ? 8 : 16;
    hdrMax_ = texelBytes_ == 8 ? 65504.0f : 3.0e38f; // the largest finite half, or nearly float's
    floatReadback_.resize(kFramesInFlight);
    floatExtent_.resize(kFramesInFlight);
}

const Texture& PbrRenderer::textureFor(int image, bool srgb) {
    auto it = textures_.find({image, srgb});
    if (it == textures_.end()) {
        it = textures_
                 .emplace(std::pair(image, srgb),
                          createTexture(app_.device, scene_.images[size_t(image)].pixels, {.srgb = srgb}))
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
    frameBindings_ = frameBindings(plan_.scene, settings_.uber);
    frameLayout_ = createSetLayout(device_, frameBindings_);
    framePool_ = createPoolFor(device_, frameBindings_, kFramesInFlight);
    uniforms_ = createUniformBuffers(app_.device, sizeof(shared::PbrFrame), kFramesInFlight);
    std::vector<shared::GpuLight> lightData;
    for (const LightType type : {LightType::Point, LightType::Spot, LightType::Directional})
        for (const Light& l : scene_.lights) // sorted by type, as the shader's loops expect
            if (l.type == type) lightData.push_back(gpuLight(l));
    if (lightData.empty()) lightData.push_back({}); // a buffer cannot be empty; the counts say 0
    lights_ = uploadBuffer(app_.device, lightData, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    frameSets_ = allocateSets(device_, framePool_, frameLayout_, kFramesInFlight);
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
        auto view = [&](int index, bool srgb, const Texture& fallback) {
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

//> pipelines
// One pipeline per variant of the plan (uber: one shader, a pipeline per blending and culling
// state, which no uniform can switch). Each specialized variant's fragment shader is the
// common one with its constants frozen and its dead code removed.
const PbrRenderer::Built& PbrRenderer::pipelineFor(const PbrMaterial& m, uint32_t variant) {
    const bool uber = settings_.uber;
    const DrawFeatures& f = plan_.variants[variant].features;
    const uint32_t state = uint32_t(f.alpha == AlphaMode::Blend) | uint32_t(f.doubleSided) << 1;
    const std::pair key(uber ? state : variant, materialTextureBits(m));
    auto it = pipelines_.find(key);
    if (it != pipelines_.end()) return it->second;
    const std::string label = uber ? " (uber)" : " (variant " + std::to_string(variant) + ")";
    SpirvShader code = checkSpirv(
        fragmentCode_.path + label, VK_SHADER_STAGE_FRAGMENT_BIT,
        specializeSpirv(fragmentCode_.words, fragmentConstants(plan_, uber ? nullptr : &f, settings_.shading)));
    SpirvShader vertexVariant = checkSpirv(vertexCode_.path + label, VK_SHADER_STAGE_VERTEX_BIT,
                                           specializeSpirv(vertexCode_.words, vertexConstants(code.inputLocations)));
    ShaderModule vertexModule = createShaderModule(device_, vertexVariant);
    ShaderModule module = createShaderModule(device_, code);
    PipelineLayout layout =
        createPipelineLayout(device_, {frameLayout_, materialLayouts_.at(key.second)}, {pushRange_});
    GraphicsPipelineDesc desc{.vertex = vertexModule.handle,
                              .fragment = module.handle,
                              .vertexCode = &vertexVariant,
                              .fragmentCode = &code,
                              .bindings = {PbrVertex::binding()},
                              .cullMode = f.doubleSided ? VkCullModeFlags(VK_CULL_MODE_NONE)
                                                        : VkCullModeFlags(VK_CULL_MODE_BACK_BIT),
                              .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
                              .samples = samples_,
                              .minSampleShading = settings_.sampleShading ? 1.0f : 0.0f,
                              .blend = f.alpha == AlphaMode::Blend,
                              .depthStencil = depthState(kPbrDepth),
                              .layout = layout,
                              .renderPass = hdrPass_};
    // The vertex attributes the variant's vertex shader still reads (no UVs without textures...).
    for (const VkVertexInputAttributeDescription& a : PbrVertex::attributes())
        if (std::count(desc.vertexCode->inputLocations.begin(), desc.vertexCode->inputLocations.end(), a.location))
            desc.attributes.push_back(a);
    if (desc.blend) desc.depthStencil->depthWriteEnable = VK_FALSE; // tested against opaque depth only
    Pipeline pipeline = createGraphicsPipeline(device_, cache_.handle, desc);
    return pipelines_
        .emplace(key, Built{std::move(vertexVariant), std::move(code), std::move(vertexModule), std::move(module),
                            std::move(layout), std::move(pipeline)})
        .first->second;
}

void PbrRenderer::createPipelines() {
    pushRange_ = {VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(shared::PbrPush)};
    // Every draw of the frame, in drawing order, with its pipeline: built (or found) once, here,
    // not looked up again in every frame.
    const auto buildStart = std::chrono::steady_clock::now();
    for (const size_t o : drawOrder(scene_, plan_)) {
        const PbrMesh& mesh = scene_.meshes[size_t(scene_.objects[o].mesh)];
        for (size_t p = 0; p < mesh.submeshes.size(); ++p) {
            const int index = materialIndex(scene_.objects[o], mesh.submeshes[p]);
            const int mat = index >= 0 ? index : defaultMaterial_;
            draws_.push_back(
                {o, &mesh.submeshes[p], mat, &pipelineFor(scene_.materials[size_t(mat)], plan_.variantOf[o][p])});
        }
    }
    std::printf("%zu pipeline(s) built for %zu variant(s) of the plan%s in %.1f ms\n", pipelines_.size(),
                plan_.variants.size(), settings_.uber ? " (uber shader)" : "",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - buildStart).count());

    // The tone-map pass: a screen-filling triangle that reads the HDR image.
    constexpr VkShaderStageFlags kFrag = VK_SHADER_STAGE_FRAGMENT_BIT;
    const std::vector<VkDescriptorSetLayoutBinding> tonemapBindings = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kFrag, nullptr}};
    tonemapSetLayout_ = createSetLayout(device_, tonemapBindings);
    tonemapPool_ = createPoolFor(device_, tonemapBindings, 1);
    tonemapSet_ = allocateSets(device_, tonemapPool_, tonemapSetLayout_, 1)[0];
    const VkPushConstantRange tonemapRange{kFrag, 0, sizeof(shared::TonemapPush)};
    tonemapLayout_ = createPipelineLayout(device_, {tonemapSetLayout_}, {tonemapRange});
    fullscreen_ = createShaderModule(device_, fullscreenCode_);
    // The scene's operator as the shader's specialization constant: the driver compiles that
    // operator alone, not a branch over all of them.
    const uint32_t toneMap = uint32_t(scene_.toneMap);
    const VkSpecializationMapEntry toneMapEntry{0, 0, sizeof toneMap};
    const VkSpecializationInfo toneMapConstant{1, &toneMapEntry, sizeof toneMap, &toneMap};
    tonemapFragment_ = createShaderModule(device_, tonemapCode_);
    tonemapPipeline_ = createGraphicsPipeline(device_, cache_.handle,
                                              {.vertex = fullscreen_.handle,
                                               .fragment = tonemapFragment_.handle,
                                               .vertexCode = &fullscreenCode_,
                                               .fragmentCode = &tonemapCode_,
                                               .fragmentConstants = &toneMapConstant,
                                               .cullMode = VK_CULL_MODE_NONE,
                                               .layout = tonemapLayout_,
                                               .renderPass = tonemapPass_});
}
//< pipelines

shared::PbrFrame PbrRenderer::camera(VkExtent2D extent) const {
    const float aspect = float(extent.width) / float(extent.height);
    const Camera& cam = scene_.camera;
    return {.view = glm::lookAt(cam.position, cam.target, cam.up),
            .projection = perspectiveDepth(cam.fovY, aspect, cam.nearPlane, cam.farPlane, kPbrDepth.reverseZ),
            .cameraPosition = {cam.position, 1.0f},
            .ambient = {scene_.ambient, 0.0f},
            .environment = {radiance_ ? 1.0f : 0.0f, float(ibl_.levels), hdrMax_, 0.0f},
            .counts = {plan_.scene.pointLights, plan_.scene.spotLights, plan_.scene.directionalLights, 0u}};
}

//> record
ImageState PbrRenderer::record(const Frame& frame, const Hook& insideHdrPass) {
    recordHdrPass(frame, insideHdrPass);
    recordTonemapPass(frame);
    recordFloatReadback(frame);
    return renderPassResult(loop_.finalLayout());
}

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
    beginRenderPass(frame.cmd, hdrPass_, hdrFramebuffers_->get(loop_, frame.imageIndex), frame.extent,
                    msaa_ > 1 ? std::initializer_list<VkClearValue>{{.color = {{0, 0, 0, 1}}},
                                                                    {},
                                                                    {.depthStencil = {kPbrDepth.clearValue(), 0}}}
                              : std::initializer_list<VkClearValue>{{.color = {{0, 0, 0, 1}}},
                                                                    {.depthStencil = {kPbrDepth.clearValue(), 0}}});
    setViewportAndScissor(frame.cmd, frame.extent);
    VkPipeline bound = VK_NULL_HANDLE;
    int boundMesh = -1;
    for (const Draw& draw : draws_) {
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
    if (inside) inside({frame.cmd, hdrPass_.handle, samples_, frameData, frame.extent});
    vkCmdEndRenderPass(frame.cmd);
    if (invocations) vkCmdEndQuery(frame.cmd, invocations, 0);
    loop_.endPass(frame);
}

void PbrRenderer::recordTonemapPass(const Frame& frame) {
    loop_.beginPass(frame, "tone-map pass");
    beginRenderPass(frame.cmd, tonemapPass_, tonemapFramebuffers_->get(loop_, frame.imageIndex), frame.extent,
                    {{.color = {{0, 0, 0, 1}}}});
    vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tonemapPipeline_);
    setViewportAndScissor(frame.cmd, frame.extent);
    vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tonemapLayout_, 0, 1, &tonemapSet_, 0, nullptr);
    const bool unorm = loop_.format() == VK_FORMAT_B8G8R8A8_UNORM || loop_.format() == VK_FORMAT_R8G8B8A8_UNORM;
    const shared::TonemapPush tonePush{scene_.exposure, unorm ? 1u : 0u, 0.0f, 0.0f};
    vkCmdPushConstants(frame.cmd, tonemapLayout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof tonePush, &tonePush);
    vkCmdDraw(frame.cmd, 3, 1, 0, 0);
    vkCmdEndRenderPass(frame.cmd);
    loop_.endPass(frame);
}

// --output-float: the HDR image as rendered, before exposure and tone mapping.
void PbrRenderer::recordFloatReadback(const Frame& frame) {
    if (app_.options.outputFloat.empty() || !loop_.readsBack(frame)) return;
    recordReadback(
        app_.device, frame.cmd, hdrImage_.handle,
        {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE},
        frame.extent, texelBytes_, floatReadback_[frame.slot]);
    floatExtent_[frame.slot] = frame.extent;
    lastFloatSlot_ = frame.slot;
}
//< record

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
std::optional<FloatImage> PbrRenderer::hdrImage() {
    if (!lastFloatSlot_) return std::nullopt;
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
    return linear;
}

PbrRenderer::~PbrRenderer() {
    loop_.waitIdle(); // nothing this renderer made may be in use when it goes, on every path out
}

} // namespace vkt
