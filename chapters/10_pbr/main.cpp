// Chapter 10: physically based shading of real scenes.
//
// Adds: scenes in JSON (scene.*) with built-in shapes, OBJ and glTF models (geometry.*, gltf.cpp);
// metallic-roughness materials with texture maps and normal mapping; point, spot and directional
// lights, an ambient term or an environment light with image-based lighting precomputed by
// compute shaders (environment.*); an HDR colour target (RGBA16F or RGBA32F), then a tone-map
// pass into the display image. --output-float writes the HDR target before tone mapping.
// Builds on chapters 01-09.
#include "app.hpp"
#include "buffers.hpp"
#include "depth.hpp"
#include "effects.hpp"
#include "environment.hpp"
#include "error.hpp"
#include "pipeline.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "scene.hpp"
#include "shader.hpp"
#include "shared.h"
#include "texture.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>

namespace {

const vkt::ChapterInfo kChapter{
    .name = "10_pbr",
    .summary = "Physically based shading: a JSON scene of spheres and models under analytic and image-based light.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags | vkt::kSceneFlags,
    .extraFlags =
        {{"--model", "FILE", "an .obj, .gltf or .glb model alone, in the default scene's light"},
         {"--msaa", "N", "samples per pixel of the HDR target (1, or what the device offers)"},
         {"--sample-shading", "", "with --msaa: run the fragment shader for every sample, not once per pixel"},
         {"--hdr-format", "rgba16f|rgba32f", "the HDR colour target (default rgba16f)"},
         {"--tonemap", "none|reinhard|aces|neutral", "override the scene's tone map"},
         {"--exposure", "X", "override the scene's exposure"},
         {"--show", "shaded|base|normal|material|diffuse|specular|D|G|F",
          "output one input or term of the shading instead of the colour"},
         {"--brdf", "ours|guide", "guide: the guide's unguarded shading functions, to see what the guards prevent"},
         {"--quality", "low|medium|high|reference",
          "MSAA, HDR format and environment sample counts together (docs/accuracy-cost.md)"},
         {"--uber", "", "one general shader for every draw, each feature switched by uniforms (for comparison)"},
         {"--irradiance-samples", "N", "environment light: samples per irradiance texel"},
         {"--prefilter-samples", "N", "environment light: samples per prefiltered texel"},
         {"--lut-samples", "N", "environment light: samples per BRDF-table texel"},
         vkt::kShaderDirFlag},
};

//> material-push
// A material as the fragment shader reads it, per draw.
vkt::shared::PbrPush materialPush(const vkt::PbrMaterial& m, const glm::mat4& model) {
    return {.model = model,
            .baseColour = m.baseColour,
            .emissiveMetallic = {m.emissive, m.metallic},
            .material = {m.roughness, m.alphaCutoff, m.normalScale, m.occlusionStrength},
            .flags = {vkt::textureBits(m.textures), uint32_t(m.alphaMode), m.doubleSided ? 1u : 0u, 0u}};
}
//< material-push

//> gpu-lights
vkt::shared::GpuLight gpuLight(const vkt::Light& l) {
    const float cosOuter = std::cos(l.outerAngle), cosInner = std::cos(l.innerAngle);
    return {.position = {l.position, float(int(l.type))},
            .direction = {l.direction, 0.0f},
            .radiance = {l.colour * l.intensity, 0.0f},
            .cone = {cosOuter, 1.0f / std::max(cosInner - cosOuter, 1e-4f), 0.0f, 0.0f}};
}
//< gpu-lights

//> debug-views
uint32_t debugView(const vkt::Options& options) {
    const std::string name = options.value("--show", "shaded");
    const char* names[] = {"shaded", "base", "normal", "material", "diffuse", "specular", "D", "G", "F"};
    for (uint32_t i = 0; i < std::size(names); ++i)
        if (name == names[i]) return i;
    throw vkt::UsageError("--show expects shaded, base, normal, material, diffuse, specular, D, G or F, got '" + name +
                          "'");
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

const Quality& quality(const vkt::Options& options) {
    const std::string name = options.value("--quality", "medium");
    for (const Quality& q : kQualities)
        if (name == q.name) return q;
    throw vkt::UsageError("--quality expects low, medium, high or reference, got '" + name + "'");
}
//< quality

VkFormat hdrFormat(const vkt::Options& options, VkFormat preset) {
    if (!options.has("--hdr-format")) return preset;
    const std::string name = options.value("--hdr-format", "");
    if (name == "rgba16f") return VK_FORMAT_R16G16B16A16_SFLOAT;
    if (name == "rgba32f") return VK_FORMAT_R32G32B32A32_SFLOAT;
    throw vkt::UsageError("--hdr-format expects rgba16f or rgba32f, got '" + name + "'");
}

vkt::HdrImage environmentRadiance(const vkt::Environment& env) {
    vkt::HdrImage image = env.image.empty() ? vkt::HdrImage{1, 1, {env.colour.r, env.colour.g, env.colour.b}}
                                            : vkt::loadRadianceHdr(env.image);
    for (float& v : image.rgb) v *= env.intensity;
    return image;
}

// The drawing order: opaque and masked first, then blended back to front (they do not write depth).
// An object is blended when any of its draws is, as the plan says.
std::vector<size_t> drawOrder(const vkt::Scene& scene, const vkt::Plan& plan) {
    std::vector<size_t> order(scene.objects.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto blended = [&](size_t i) {
        return std::any_of(plan.variantOf[i].begin(), plan.variantOf[i].end(),
                           [&](uint32_t v) { return plan.variants[v].features.alpha == vkt::AlphaMode::Blend; });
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

void run(const vkt::Options& options) {
    const std::string defaultScene = vkt::buildDirectory() + "/assets/scenes/default.json";
    if (!options.scene.empty() && options.has("--model"))
        throw vkt::UsageError("--scene and --model exclude each other");
    // Files first, before any Vulkan object: a bad scene is one clear error.
    vkt::Scene scene = options.has("--model") ? vkt::modelScene(defaultScene, options.value("--model", ""))
                                              : vkt::loadScene(options.scene.empty() ? defaultScene : options.scene);
    if (options.has("--tonemap")) scene.toneMap = vkt::parseToneMap(options.value("--tonemap", ""));
    if (options.has("--exposure")) {
        const std::optional<double> x = vkt::parseDouble(options.value("--exposure", ""));
        if (!x || !(*x >= 1e-6 && *x <= 1e6)) throw vkt::UsageError("--exposure expects a number from 1e-6 to 1e6");
        scene.exposure = float(*x);
    }
    const Quality& preset = quality(options);
    const VkFormat hdr = hdrFormat(options, preset.hdr);
    const uint32_t shown = debugView(options);
    const std::string brdf = options.value("--brdf", "ours");
    if (brdf != "ours" && brdf != "guide") throw vkt::UsageError("--brdf expects ours or guide, got '" + brdf + "'");
    const bool msaaGiven = options.has("--msaa");
    const uint32_t msaaAsked = options.uintValue("--msaa", preset.msaa, 1, 64);
    vkt::IblSettings iblSettings;
    iblSettings.irradianceSamples = options.uintValue("--irradiance-samples", preset.irradianceSamples, 1, 1u << 16);
    iblSettings.prefilterSamples = options.uintValue("--prefilter-samples", preset.prefilterSamples, 1, 1u << 16);
    iblSettings.lutSamples = options.uintValue("--lut-samples", preset.lutSamples, 1, 1u << 16);
    const std::optional<vkt::HdrImage> radiance =
        scene.environment ? std::optional(environmentRadiance(*scene.environment)) : std::nullopt;
    // Triangles without a material (a glTF primitive may have none) use glTF's default material.
    const int defaultMaterial = int(scene.materials.size());
    scene.materials.push_back(vkt::PbrMaterial{.name = "default"});
    auto materialOf = [&](const vkt::SceneObject& o, const vkt::PbrSubmesh& s) {
        const int index = vkt::materialIndex(o, s);
        return index >= 0 ? index : defaultMaterial;
    };
    const bool uber = options.has("--uber");
    // The sample count asked for; the device may offer less (set below, once it is known).
    vkt::Plan plan = vkt::makePlan(scene, msaaAsked);
    const std::string dir = vkt::shaderDirectory(options);
    const vkt::SpirvShader vertexCode = vkt::loadSpirv(dir + "/pbr.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    const vkt::SpirvShader fragmentCode = vkt::loadSpirv(dir + "/pbr.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);
    const vkt::SpirvShader fullscreenCode = vkt::loadSpirv(dir + "/fullscreen.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    const vkt::SpirvShader tonemapCode = vkt::loadSpirv(dir + "/tonemap.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);
    if (options.printPlan) { // the plan, and what each variant's shader keeps, without a GPU
        std::printf("%s", vkt::planReport(plan, fragmentCode.words, shown, brdf == "guide").c_str());
        return;
    }
    size_t triangles = 0;
    for (const vkt::PbrMesh& m : scene.meshes) triangles += m.indices.size() / 3;
    std::printf("scene %s: %zu objects, %zu meshes (%zu triangles), %zu materials, %zu images, %zu lights, %s\n",
                scene.file.c_str(), scene.objects.size(), scene.meshes.size(), triangles, scene.materials.size() - 1,
                scene.images.size(), scene.lights.size(),
                radiance ? (scene.environment->image.empty() ? "a constant environment" : "an environment image")
                         : "ambient light");

    vkt::RenderApp app(kChapter, options,
                       {.requiredFeatures = {vkt::Feature::Synchronization2},
                        .optionalFeatures = {vkt::Feature::SamplerAnisotropy, vkt::Feature::SampleRateShading}});
    vkt::FrameLoop& loop = app.loop;
    const VkDevice device = app.device.handle;
    // The preset's sample count, or the largest the device offers below it; --msaa exactly, or an error.
    const VkSampleCountFlags offered =
        app.device.info.limits.framebufferColorSampleCounts & app.device.info.limits.framebufferDepthSampleCounts;
    uint32_t msaa = msaaGiven ? msaaAsked : 1;
    if (!msaaGiven)
        for (uint32_t n = preset.msaa; n > 1; n /= 2)
            if (offered & n) {
                msaa = n;
                break;
            }
    plan.scene.samples = msaa;
    const bool sampleShading = options.has("--sample-shading");
    if (sampleShading && msaa == 1) throw vkt::UsageError("--sample-shading needs --msaa (or a preset) above 1");
    if (sampleShading && !app.device.has(vkt::Feature::SampleRateShading))
        throw vkt::Error("--sample-shading: " + app.device.info.name + " does not offer the sampleRateShading feature");
    const auto samples = static_cast<VkSampleCountFlagBits>(msaa);
    if ((msaa & (msaa - 1)) != 0 || (offered & samples) == 0)
        throw vkt::UsageError("--msaa " + std::to_string(msaa) + ": " + app.device.info.name + " offers " +
                              vkt::sampleCountsString(app.device.info.limits.framebufferColorSampleCounts) +
                              " samples");

    //> ibl
    // The environment light's maps are computed once, here. A scene without one builds none of
    // it (its variants have no such bindings); only the uber shader needs black 1x1 stand-ins.
    const vkt::Ibl ibl = radiance ? vkt::buildIbl(app.device, *radiance, iblSettings, dir)
                         : uber   ? vkt::placeholderIbl(app.device) // the uber shader's layout has the bindings anyway
                                  : vkt::Ibl{};
    if (radiance)
        std::printf("environment light: %ux%u, maps built in %.1f ms; GPU ms: irradiance %.3f (%u samples), "
                    "BRDF table %.3f (%u), prefiltered %.3f (%u)\n",
                    radiance->width, radiance->height, ibl.buildMs, ibl.irradianceMs, iblSettings.irradianceSamples,
                    ibl.tableMs, iblSettings.lutSamples, ibl.prefilterMs, iblSettings.prefilterSamples);
    //< ibl

    //> hdr-pass
    // Pass 1 renders into the HDR image and leaves it for the tone-map pass to sample. All frames
    // in flight share that image (and the depth and multisampled ones): this frame's writes wait
    // for the previous frame's tone-map reads and float read-back (write-after-read), which the
    // pass's incoming dependency adds to chapter 04's.
    const VkFormat depthFormat = vkt::chooseDepthFormat(app.device);
    vkt::RenderPassDesc hdrDesc = vkt::colourPass(hdr, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    hdrDesc.attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    hdrDesc.in.srcStageMask |= VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
    hdrDesc.out = {.srcSubpass = 0,
                   .dstSubpass = VK_SUBPASS_EXTERNAL,
                   .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                   .dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                   .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                   .dstAccessMask = VK_ACCESS_SHADER_READ_BIT};
    if (msaa > 1) vkt::addMultisampling(hdrDesc, samples); // attachment 0 multisampled, 1 the HDR image
    vkt::addDepth(hdrDesc, depthFormat);
    const vkt::RenderPass hdrPass = vkt::createRenderPass(device, hdrDesc);
    //< hdr-pass
    const vkt::RenderPass tonemapPass =
        vkt::createRenderPass(device, vkt::colourPass(loop.format(), loop.finalLayout()));

    // Samplers: one for material textures (trilinear, anisotropic where offered), one for the
    // environment maps (u wraps around, v clamps at the poles), one nearest for the HDR image.
    uint32_t maxLevels = 1;
    std::map<std::pair<int, bool>, vkt::Texture> textures; // (image, sRGB) -> texture
    auto textureFor = [&](int image, bool srgb) -> const vkt::Texture& {
        auto it = textures.find({image, srgb});
        if (it == textures.end()) {
            it = textures
                     .emplace(std::pair(image, srgb),
                              vkt::createTexture(app.device, scene.images[size_t(image)].pixels, {.srgb = srgb}))
                     .first;
            maxLevels = std::max(maxLevels, it->second.image.mipLevels);
        }
        return it->second;
    };
    const vkt::Texture white = vkt::createTexture(app.device, {1, 1, {255, 255, 255, 255}}, {.srgb = false});
    const vkt::Texture flatNormal = vkt::createTexture(app.device, {1, 1, {128, 128, 255, 255}}, {.srgb = false});
    for (const vkt::PbrMaterial& m : scene.materials) {
        const vkt::MaterialTextures& t = m.textures;
        for (const auto& [index, srgb] :
             {std::pair(t.baseColour, true), std::pair(t.metallicRoughness, false), std::pair(t.normal, false),
              std::pair(t.occlusion, false), std::pair(t.emissive, true)})
            if (index >= 0) textureFor(index, srgb);
    }
    const vkt::Sampler materialSampler = vkt::createSampler(
        app.device, {.anisotropy = app.device.info.limits.maxSamplerAnisotropy, .mipLevels = maxLevels});
    const vkt::Sampler environmentSampler = vkt::createSampler(
        app.device, {.mipLevels = ibl.levels, .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});
    const vkt::Sampler lutSampler =
        vkt::createSampler(app.device, {.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});
    const vkt::Sampler hdrSampler = vkt::createSampler(
        app.device, {.filter = VK_FILTER_NEAREST, .addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});

    //> descriptors
    // Set 0 (per frame in flight): the frame's uniforms, the lights, the environment maps; set 1
    // (per material): its textures. A specialized variant's layouts hold only the bindings its
    // shader reads (effects.cpp); the uber shader's hold all, with 1x1 stand-ins for what is absent.
    constexpr VkShaderStageFlags kFrag = VK_SHADER_STAGE_FRAGMENT_BIT;
    const std::vector<VkDescriptorSetLayoutBinding> frameBindings = vkt::frameBindings(plan.scene, uber);
    const vkt::DescriptorSetLayout frameLayout = vkt::createSetLayout(device, frameBindings);
    const vkt::DescriptorPool framePool = vkt::createPoolFor(device, frameBindings, vkt::kFramesInFlight);
    const std::vector<vkt::Buffer> uniforms =
        vkt::createUniformBuffers(app.device, sizeof(vkt::shared::PbrFrame), vkt::kFramesInFlight);
    std::vector<vkt::shared::GpuLight> lightData;
    for (const vkt::LightType type : {vkt::LightType::Point, vkt::LightType::Spot, vkt::LightType::Directional})
        for (const vkt::Light& l : scene.lights) // sorted by type, as the shader's loops expect
            if (l.type == type) lightData.push_back(gpuLight(l));
    if (lightData.empty()) lightData.push_back({}); // a buffer cannot be empty; the counts say 0
    const vkt::Buffer lights =
        vkt::uploadBuffer(app.device, lightData, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    const std::vector<VkDescriptorSet> frameSets =
        vkt::allocateSets(device, framePool, frameLayout, vkt::kFramesInFlight);
    for (uint32_t i = 0; i < vkt::kFramesInFlight; ++i)
        for (const VkDescriptorSetLayoutBinding& b : frameBindings) {
            if (b.binding == 0) vkt::writeUniformDescriptor(device, frameSets[i], 0, uniforms[i]);
            if (b.binding == 1)
                vkt::writeBufferDescriptor(device, frameSets[i], 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lights.handle);
            if (b.binding == 2)
                vkt::writeSamplerDescriptor(device, frameSets[i], 2, ibl.irradiance.view, environmentSampler);
            if (b.binding == 3)
                vkt::writeSamplerDescriptor(device, frameSets[i], 3, ibl.prefiltered.view, environmentSampler);
            if (b.binding == 4) vkt::writeSamplerDescriptor(device, frameSets[i], 4, ibl.brdfLut.view, lutSampler);
        }
    // One set layout per combination of textures that materials have (uber: one for all).
    const uint32_t materialCount = uint32_t(scene.materials.size()); // at least the default
    const vkt::DescriptorPool materialPool = vkt::createPoolFor(device, vkt::materialBindings(0, true), materialCount);
    std::map<uint32_t, vkt::DescriptorSetLayout> materialLayouts;
    std::vector<VkDescriptorSet> materialSets(materialCount, VK_NULL_HANDLE);
    // The texture bindings a material's set holds: its own, or all five for the uber shader.
    auto textureBits = [&](const vkt::PbrMaterial& m) { return uber ? 31u : vkt::textureBits(m.textures); };
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        const uint32_t bits = textureBits(scene.materials[i]);
        const std::vector<VkDescriptorSetLayoutBinding> bindings = vkt::materialBindings(bits, uber);
        auto it = materialLayouts.find(bits);
        if (it == materialLayouts.end())
            it = materialLayouts.emplace(bits, vkt::createSetLayout(device, bindings)).first;
        if (bindings.empty()) continue; // nothing to bind: the variant reads no texture
        materialSets[i] = vkt::allocateSets(device, materialPool, it->second.handle, 1)[0];
        const vkt::MaterialTextures& t = scene.materials[i].textures;
        auto view = [&](int index, bool srgb, const vkt::Texture& fallback) {
            return index >= 0 ? textureFor(index, srgb).image.view : fallback.image.view;
        };
        const VkImageView views[5] = {view(t.baseColour, true, white), view(t.metallicRoughness, false, white),
                                      view(t.normal, false, flatNormal), view(t.occlusion, false, white),
                                      view(t.emissive, true, white)};
        for (const VkDescriptorSetLayoutBinding& b : bindings)
            vkt::writeSamplerDescriptor(device, materialSets[i], b.binding, views[b.binding], materialSampler);
    }
    //< descriptors

    //> pipelines
    // One pipeline per variant of the plan (uber: one shader, a pipeline per blending and culling
    // state, which no uniform can switch). Each specialized variant's fragment shader is the
    // common one with its constants frozen and its dead code removed.
    const VkPushConstantRange pushRange{VK_SHADER_STAGE_VERTEX_BIT | kFrag, 0, sizeof(vkt::shared::PbrPush)};
    vkt::PipelineCache cache(app.device);
    struct Built {
        vkt::SpirvShader vertexCode, code;
        vkt::ShaderModule vertexModule, module;
        vkt::PipelineLayout layout;
        vkt::Pipeline pipeline;
    };
    std::map<std::pair<uint32_t, uint32_t>, Built> pipelines; // (variant or blend/cull state, texture bits)
    const auto buildStart = std::chrono::steady_clock::now();
    auto pipelineFor = [&](const vkt::PbrMaterial& m, uint32_t variant) -> const Built& {
        const vkt::DrawFeatures& f = plan.variants[variant].features;
        const uint32_t state = uint32_t(f.alpha == vkt::AlphaMode::Blend) | uint32_t(f.doubleSided) << 1;
        const std::pair key(uber ? state : variant, textureBits(m));
        auto it = pipelines.find(key);
        if (it != pipelines.end()) return it->second;
        vkt::SpirvShader code =
            vkt::checkSpirv(fragmentCode.path + (uber ? " (uber)" : " (variant " + std::to_string(variant) + ")"),
                            VK_SHADER_STAGE_FRAGMENT_BIT,
                            vkt::specializeSpirv(fragmentCode.words, vkt::fragmentConstants(plan, uber ? nullptr : &f,
                                                                                            shown, brdf == "guide")));
        vkt::SpirvShader vertexVariant =
            vkt::checkSpirv(vertexCode.path + (uber ? " (uber)" : " (variant " + std::to_string(variant) + ")"),
                            VK_SHADER_STAGE_VERTEX_BIT,
                            vkt::specializeSpirv(vertexCode.words, vkt::vertexConstants(code.inputLocations)));
        vkt::ShaderModule vertexModule = vkt::createShaderModule(device, vertexVariant);
        vkt::ShaderModule module = vkt::createShaderModule(device, code);
        vkt::PipelineLayout layout =
            vkt::createPipelineLayout(device, {frameLayout, materialLayouts.at(key.second)}, {pushRange});
        vkt::GraphicsPipelineDesc desc{.vertex = vertexModule.handle,
                                       .fragment = module.handle,
                                       .vertexCode = &vertexVariant,
                                       .fragmentCode = &code,
                                       .bindings = {vkt::PbrVertex::binding()},
                                       .cullMode = f.doubleSided ? VkCullModeFlags(VK_CULL_MODE_NONE)
                                                                 : VkCullModeFlags(VK_CULL_MODE_BACK_BIT),
                                       .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
                                       .samples = samples,
                                       .minSampleShading = sampleShading ? 1.0f : 0.0f,
                                       .blend = f.alpha == vkt::AlphaMode::Blend,
                                       .depthStencil = vkt::depthState({}),
                                       .layout = layout,
                                       .renderPass = hdrPass};
        // The vertex attributes the variant's vertex shader still reads (no UVs without textures...).
        for (const VkVertexInputAttributeDescription& a : vkt::PbrVertex::attributes())
            if (std::count(desc.vertexCode->inputLocations.begin(), desc.vertexCode->inputLocations.end(), a.location))
                desc.attributes.push_back(a);
        if (desc.blend) desc.depthStencil->depthWriteEnable = VK_FALSE; // tested against opaque depth only
        vkt::Pipeline pipeline = vkt::createGraphicsPipeline(device, cache.handle, desc);
        return pipelines
            .emplace(key, Built{std::move(vertexVariant), std::move(code), std::move(vertexModule), std::move(module),
                                std::move(layout), std::move(pipeline)})
            .first->second;
    };
    // Every draw of the frame, in drawing order, with its pipeline: built (or found) once, here,
    // not looked up again in every frame.
    struct Draw {
        size_t object;
        const vkt::PbrSubmesh* part;
        int material;
        const Built* built;
    };
    std::vector<Draw> draws;
    for (const size_t o : drawOrder(scene, plan)) {
        const vkt::PbrMesh& mesh = scene.meshes[size_t(scene.objects[o].mesh)];
        for (size_t p = 0; p < mesh.submeshes.size(); ++p) {
            const int mat = materialOf(scene.objects[o], mesh.submeshes[p]);
            draws.push_back(
                {o, &mesh.submeshes[p], mat, &pipelineFor(scene.materials[size_t(mat)], plan.variantOf[o][p])});
        }
    }
    std::printf("%zu pipeline(s) built for %zu variant(s) of the plan%s in %.1f ms\n", pipelines.size(),
                plan.variants.size(), uber ? " (uber shader)" : "",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - buildStart).count());

    // The tone-map pass: a screen-filling triangle that reads the HDR image.
    const std::vector<VkDescriptorSetLayoutBinding> tonemapBindings = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kFrag, nullptr}};
    const vkt::DescriptorSetLayout tonemapSetLayout = vkt::createSetLayout(device, tonemapBindings);
    const vkt::DescriptorPool tonemapPool = vkt::createPoolFor(device, tonemapBindings, 1);
    const VkDescriptorSet tonemapSet = vkt::allocateSets(device, tonemapPool, tonemapSetLayout, 1)[0];
    const VkPushConstantRange tonemapRange{kFrag, 0, sizeof(vkt::shared::TonemapPush)};
    const vkt::PipelineLayout tonemapLayout = vkt::createPipelineLayout(device, {tonemapSetLayout}, {tonemapRange});
    const vkt::ShaderModule fullscreen = vkt::createShaderModule(device, fullscreenCode);
    const vkt::ShaderModule tonemapFragment = vkt::createShaderModule(device, tonemapCode);
    const vkt::Pipeline tonemapPipeline = vkt::createGraphicsPipeline(device, cache.handle,
                                                                      {.vertex = fullscreen.handle,
                                                                       .fragment = tonemapFragment.handle,
                                                                       .vertexCode = &fullscreenCode,
                                                                       .fragmentCode = &tonemapCode,
                                                                       .cullMode = VK_CULL_MODE_NONE,
                                                                       .layout = tonemapLayout,
                                                                       .renderPass = tonemapPass});
    //< pipelines

    //> targets
    // The HDR image, the multisampled colour and the depth follow the display's size: recreated
    // with the swapchain, and the tone-map pass's descriptor pointed at the new HDR image (the
    // frame loop has waited for the GPU before a recreation, so no frame uses the old one).
    vkt::Image hdrImage, msaaImage, depthImage;
    vkt::FramebufferSet hdrFramebuffers(
        device, hdrPass,
        [&](VkExtent2D extent) {
            hdrImage = vkt::createImage2D(app.device, extent, hdr,
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                              VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
            if (msaa > 1)
                msaaImage = vkt::createImage2D(
                    app.device, extent, hdr,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples);
            depthImage = vkt::createDepthImage(app.device, extent, depthFormat, samples);
            vkt::writeSamplerDescriptor(device, tonemapSet, 0, hdrImage.view, hdrSampler);
        },
        [&](VkImageView) {
            return msaa > 1 ? std::vector<VkImageView>{msaaImage.view, hdrImage.view, depthImage.view}
                            : std::vector<VkImageView>{hdrImage.view, depthImage.view};
        });
    vkt::FramebufferSet tonemapFramebuffers(device, tonemapPass);
    //< targets

    std::vector<vkt::GpuMesh> meshes;
    for (const vkt::PbrMesh& m : scene.meshes) {
        meshes.push_back(
            {vkt::uploadBuffer(app.device, m.vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                               VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT),
             vkt::uploadBuffer(app.device, m.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                               VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT),
             uint32_t(m.indices.size()), VK_INDEX_TYPE_UINT32});
    }
    const bool readFloat = !options.outputFloat.empty();
    const uint32_t texelBytes = hdr == VK_FORMAT_R16G16B16A16_SFLOAT ? 8 : 16;
    const float hdrMax = texelBytes == 8 ? 65504.0f : 3.0e38f; // the largest finite half, or nearly float's
    std::vector<vkt::Buffer> floatReadback(vkt::kFramesInFlight);
    std::vector<VkExtent2D> floatExtent(vkt::kFramesInFlight);
    std::optional<uint32_t> lastFloatSlot;

    //> record
    auto record = [&](const vkt::Frame& frame) {
        const float aspect = float(frame.extent.width) / float(frame.extent.height);
        const vkt::Camera& cam = scene.camera;
        const vkt::shared::PbrFrame frameData{
            .view = glm::lookAt(cam.position, cam.target, cam.up),
            .projection = vkt::perspectiveDepth(cam.fovY, aspect, cam.nearPlane, cam.farPlane, false),
            .cameraPosition = {cam.position, 1.0f},
            .ambient = {scene.ambient, 0.0f},
            .environment = {radiance ? 1.0f : 0.0f, float(ibl.levels), hdrMax, 0.0f},
            .counts = {plan.scene.pointLights, plan.scene.spotLights, plan.scene.directionalLights, 0u}};
        std::memcpy(uniforms[frame.slot].mapped, &frameData, sizeof frameData);

        loop.beginPass(frame, "pbr pass");
        vkt::beginRenderPass(
            frame.cmd, hdrPass, hdrFramebuffers.get(loop, frame.imageIndex), frame.extent,
            msaa > 1 ? std::initializer_list<VkClearValue>{{.color = {{0, 0, 0, 1}}}, {}, {.depthStencil = {1.0f, 0}}}
                     : std::initializer_list<VkClearValue>{{.color = {{0, 0, 0, 1}}}, {.depthStencil = {1.0f, 0}}});
        vkt::setViewportAndScissor(frame.cmd, frame.extent);
        VkPipeline bound = VK_NULL_HANDLE;
        int boundMesh = -1;
        for (const Draw& draw : draws) {
            const vkt::SceneObject& object = scene.objects[draw.object];
            if (object.mesh != boundMesh) meshes[size_t(boundMesh = object.mesh)].bind(frame.cmd);
            const Built& built = *draw.built;
            if (built.pipeline.handle != bound) {
                vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = built.pipeline.handle);
                vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, built.layout.handle, 0, 1,
                                        &frameSets[frame.slot], 0, nullptr);
            }
            const vkt::shared::PbrPush push = materialPush(scene.materials[size_t(draw.material)], object.transform);
            vkCmdPushConstants(frame.cmd, built.layout.handle, pushRange.stageFlags, 0, sizeof push, &push);
            if (materialSets[size_t(draw.material)] != VK_NULL_HANDLE)
                vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, built.layout.handle, 1, 1,
                                        &materialSets[size_t(draw.material)], 0, nullptr);
            vkCmdDrawIndexed(frame.cmd, draw.part->indexCount, 1, draw.part->firstIndex, 0, 0);
        }
        vkCmdEndRenderPass(frame.cmd);
        loop.endPass(frame);

        loop.beginPass(frame, "tone-map pass");
        vkt::beginRenderPass(frame.cmd, tonemapPass, tonemapFramebuffers.get(loop, frame.imageIndex), frame.extent,
                             {{.color = {{0, 0, 0, 1}}}});
        vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tonemapPipeline);
        vkt::setViewportAndScissor(frame.cmd, frame.extent);
        vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tonemapLayout, 0, 1, &tonemapSet, 0,
                                nullptr);
        const bool unorm = loop.format() == VK_FORMAT_B8G8R8A8_UNORM || loop.format() == VK_FORMAT_R8G8B8A8_UNORM;
        const vkt::shared::TonemapPush tonePush{scene.exposure, uint32_t(scene.toneMap), unorm ? 1u : 0u, 0.0f};
        vkCmdPushConstants(frame.cmd, tonemapLayout, kFrag, 0, sizeof tonePush, &tonePush);
        vkCmdDraw(frame.cmd, 3, 1, 0, 0);
        vkCmdEndRenderPass(frame.cmd);
        loop.endPass(frame);

        // --output-float: the HDR image as rendered, before exposure and tone mapping.
        if (readFloat && loop.readsBack(frame)) {
            vkt::Buffer& buffer = floatReadback[frame.slot];
            const VkDeviceSize bytes = VkDeviceSize(frame.extent.width) * frame.extent.height * texelBytes;
            if (buffer.size < bytes)
                buffer = vkt::createBuffer(app.device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
            vkt::imageBarrier(
                frame.cmd, hdrImage.handle,
                {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE},
                {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
            vkt::copyImageToBuffer(frame.cmd, hdrImage.handle, frame.extent, buffer.handle);
            vkt::copyToHostBarrier(frame.cmd);
            floatExtent[frame.slot] = frame.extent;
            lastFloatSlot = frame.slot;
        }
        return vkt::renderPassResult(loop.finalLayout());
    };
    //< record

    while (const std::optional<vkt::Frame> frame = loop.begin()) loop.end(*frame, record(*frame));

    // The HDR read-back as linear RGB floats.
    std::optional<vkt::FloatImage> linear;
    if (lastFloatSlot) {
        loop.waitIdle();
        const vkt::Buffer& buffer = floatReadback[*lastFloatSlot];
        buffer.invalidate();
        const VkExtent2D e = floatExtent[*lastFloatSlot];
        linear = vkt::FloatImage{e.width, e.height, std::vector<float>(size_t(e.width) * e.height * 3)};
        for (size_t i = 0; i < size_t(e.width) * e.height; ++i)
            for (size_t c = 0; c < 3; ++c)
                linear->rgb[i * 3 + c] =
                    texelBytes == 16 ? static_cast<const float*>(buffer.mapped)[i * 4 + c]
                                     : glm::unpackHalf1x16(static_cast<const uint16_t*>(buffer.mapped)[i * 4 + c]);
    }
    app.finish(linear ? &*linear : nullptr);
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
