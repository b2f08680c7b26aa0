// Chapter 10: the pipelines of the plan's variants (renderer.hpp).
#include "renderer.hpp"

#include "app.hpp"
#include "error.hpp"
#include "untrusted.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace vkt {

namespace {

//> alpha-over
// glTF's BLEND alpha mode: the colour over what is behind it, weighted by its alpha (not
// premultiplied); alpha accumulates the same way.
constexpr VkPipelineColorBlendAttachmentState kAlphaOver{.blendEnable = VK_TRUE,
                                                         .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
                                                         .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                                         .colorBlendOp = VK_BLEND_OP_ADD,
                                                         .srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
                                                         .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                                         .alphaBlendOp = VK_BLEND_OP_ADD,
                                                         .colorWriteMask =
                                                             VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                                             VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT};
//< alpha-over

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
    throwIfStopRequested(); // a signal between pipelines: each may take a second to compile
    const std::string label = uber ? " (uber)" : " (variant " + std::to_string(variant) + ")";
    SpirvShader code = checkSpirv(
        fragmentCode_.path + label, VK_SHADER_STAGE_FRAGMENT_BIT,
        specializeSpirv(fragmentCode_.words, fragmentConstants(plan_, uber ? nullptr : &f, settings_.shading)));
    SpirvShader vertexVariant = checkSpirv(vertexCode_.path + label, VK_SHADER_STAGE_VERTEX_BIT,
                                           specializeSpirv(vertexCode_.words, vertexConstants(code.inputLocations)));
    // What the specialized shader still reads must be in its layout: a driver reading a binding
    // the layout lacks may crash, so the plan's mistake is an error of ours instead.
    const std::string missing = missingBinding(code.words, {frameBindings_, materialBindings(key.second, uber)});
    if (!missing.empty())
        throw Error("shader " + printable(code.path, 300) + ": reads " + missing +
                    ", which the plan's pipeline layout leaves out");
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
                              .colourBlend = f.alpha == AlphaMode::Blend ? kAlphaOver : kNoBlending,
                              .depthStencil = depthState(kPbrDepth),
                              .layout = layout,
                              .renderPass = hdr_->renderPass(),
                              .rendering = &hdr_->desc()};
    // The vertex attributes the variant's vertex shader still reads (no UVs without textures...).
    for (const VkVertexInputAttributeDescription& a : PbrVertex::attributes())
        if (std::count(desc.vertexCode->inputLocations.begin(), desc.vertexCode->inputLocations.end(), a.location))
            desc.attributes.push_back(a);
    if (desc.colourBlend.blendEnable)
        desc.depthStencil->depthWriteEnable = VK_FALSE; // tested against opaque depth only
    Pipeline pipeline = createGraphicsPipeline(device_, cache_.handle, desc);
    return pipelines_
        .emplace(key, Built{std::move(layout), std::move(pipeline)}) // the modules go at the end of this scope
        .first->second;
}

void PbrRenderer::createPipelines() {
    pushRange_ = {VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(shared::PbrPush)};
    createScenePipelines();

    // The tone-map pass: a screen-filling triangle that reads the HDR image.
    const std::vector<VkDescriptorSetLayoutBinding> tonemapBindings = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    tonemapSetLayout_ = createSetLayout(device_, tonemapBindings);
    tonemapPool_ = createPoolFor(device_, tonemapBindings, 1);
    tonemapSet_ = allocateSets(device_, tonemapPool_, tonemapSetLayout_, 1)[0];
    const VkPushConstantRange tonemapRange{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(shared::TonemapPush)};
    tonemapLayout_ = createPipelineLayout(device_, {tonemapSetLayout_}, {tonemapRange});
    createTonemapPipeline();
}

// The draws of the scene in the HDR pass, and the background behind them: made for the pass's
// sample count, so the MSAA knob makes them again (turnKnobs).
void PbrRenderer::createScenePipelines() {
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
    if (scene_.environmentBackground) createBackgroundPipeline();
}

// The tone map's pipeline for the scene's operator: the tone-map knob makes it again (turnKnobs).
void PbrRenderer::createTonemapPipeline() {
    // The scene's operator as the shader's specialization constant: the driver compiles that
    // operator alone, not a branch over all of them.
    const uint32_t toneMap = uint32_t(scene_.toneMap);
    const VkSpecializationMapEntry toneMapEntry{0, 0, sizeof toneMap};
    const VkSpecializationInfo toneMapConstant{1, &toneMapEntry, sizeof toneMap, &toneMap};
    // The modules live only while the pipeline is made.
    const ShaderModule fullscreen = createShaderModule(device_, fullscreenCode_);
    const ShaderModule tonemapFragment = createShaderModule(device_, tonemapCode_);
    tonemapPipeline_ = createGraphicsPipeline(device_, cache_.handle,
                                              {.vertex = fullscreen.handle,
                                               .fragment = tonemapFragment.handle,
                                               .vertexCode = &fullscreenCode_,
                                               .fragmentCode = &tonemapCode_,
                                               .fragmentConstants = &toneMapConstant,
                                               .cullMode = VK_CULL_MODE_NONE,
                                               .layout = tonemapLayout_,
                                               .renderPass = tonemap_->renderPass(),
                                               .rendering = &tonemap_->desc()});
}
//< pipelines

// The environment behind the scene: the HDR pass's samples and formats, the environment's base
// level as its one binding, the view rays as push constants. Its depth test passes only where the
// depth is still the clear value, the far plane of reverse-Z (0): where nothing was drawn. It
// writes no depth, so whatever the pass draws after it is not hidden by it.
void PbrRenderer::createBackgroundPipeline() {
    const std::vector<VkDescriptorSetLayoutBinding> bindings = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    backgroundSetLayout_ = createSetLayout(device_, bindings);
    backgroundPool_ = createPoolFor(device_, bindings, 1);
    backgroundSet_ = allocateSets(device_, backgroundPool_, backgroundSetLayout_, 1)[0];
    writeSamplerDescriptor(device_, backgroundSet_, 0, ibl_.environment.view, environmentSampler_);
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                    sizeof(shared::BackgroundPush)};
    backgroundLayout_ = createPipelineLayout(device_, {backgroundSetLayout_}, {range});
    static_assert(kPbrDepth.reverseZ, "the background sits at depth 0, the far plane of reverse-Z");
    //> background-depth
    VkPipelineDepthStencilStateCreateInfo depth = depthState(kPbrDepth);
    depth.depthCompareOp = VK_COMPARE_OP_GREATER_OR_EQUAL; // 0 >= 0 where the clear value is left
    depth.depthWriteEnable = VK_FALSE;
    //< background-depth
    const ShaderModule vertex = createShaderModule(device_, backgroundVertexCode_);
    const ShaderModule fragment = createShaderModule(device_, backgroundFragmentCode_);
    backgroundPipeline_ = createGraphicsPipeline(device_, cache_.handle,
                                                 {.vertex = vertex.handle,
                                                  .fragment = fragment.handle,
                                                  .vertexCode = &backgroundVertexCode_,
                                                  .fragmentCode = &backgroundFragmentCode_,
                                                  .cullMode = VK_CULL_MODE_NONE,
                                                  .samples = samples_,
                                                  .depthStencil = depth,
                                                  .layout = backgroundLayout_,
                                                  .renderPass = hdr_->renderPass(),
                                                  .rendering = &hdr_->desc()});
}

} // namespace vkt
