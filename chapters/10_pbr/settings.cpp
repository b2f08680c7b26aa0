// Chapter 10: the command line and the scene (renderer.hpp): the flags, the quality presets, the
// settings they give, and the scene they name.
#include "renderer.hpp"

#include "app.hpp"
#include "error.hpp"
#include "overlay.hpp"
#include "untrusted.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace vkt {

std::vector<ExtraFlag> pbrFlags() {
    return {
        {"--model", "FILE", "an .obj, .gltf or .glb model alone, in the default scene's light"},
        {"--msaa", "N", "samples per pixel of the HDR target (1, or what the device offers)"},
        {"--sample-shading", "", "with --msaa: run the fragment shader for every sample, not once per pixel"},
        {"--count-fragments", "", "count the HDR pass's fragment shader invocations (a pipeline statistics query)"},
        {"--hdr-format", "rgba16f|rgba32f", "the HDR colour target (default rgba16f)"},
        {"--tonemap", "none|reinhard|aces|aces-fitted|aces-reference|neutral", "override the scene's tone map"},
        {"--background", "environment|color", "override the scene's background (color: the scene's colour, or black)"},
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
        {"--prefilter-width", "N", "environment light: the prefiltered map's width (level 0; default 128)"},
        kCameraOrbitFlag,
        kOverlayFlag,
        kShaderDirFlag,
        kDynamicRenderingFlag,
    };
}

namespace {

//> debug-views
uint32_t debugView(const Options& options) {
    const std::string name = options.value("--show", "shaded");
    const char* names[] = {"shaded", "base", "normal", "material", "diffuse", "specular", "D", "G", "F"};
    for (uint32_t i = 0; i < std::size(names); ++i)
        if (name == names[i]) return i;
    throw UsageError("--show expects shaded, base, normal, material, diffuse, specular, D, G or F, got " +
                     quote(name, 120, '\''));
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
    throw UsageError("--quality expects low, medium, high or reference, got " + quote(name, 120, '\''));
}
//< quality

void applyPreset(PbrSettings& s, const Quality& q) {
    s.quality = q.name;
    s.hdr = q.hdr;
    s.msaa = q.msaa;
    s.msaaExact = false;
    s.ibl.irradianceSamples = q.irradianceSamples;
    s.ibl.prefilterSamples = q.prefilterSamples;
    s.ibl.lutSamples = q.lutSamples;
}

VkFormat hdrFormat(const Options& options, VkFormat preset) {
    if (!options.has("--hdr-format")) return preset;
    const std::string name = options.value("--hdr-format", "");
    if (name == "rgba16f") return VK_FORMAT_R16G16B16A16_SFLOAT;
    if (name == "rgba32f") return VK_FORMAT_R32G32B32A32_SFLOAT;
    throw UsageError("--hdr-format expects rgba16f or rgba32f, got " + quote(name, 120, '\''));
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
    s.quality = preset.name;
    s.hdr = hdrFormat(options, preset.hdr);
    s.shading.view = debugView(options);
    const std::string brdf = options.value("--brdf", "ours");
    if (brdf != "ours" && brdf != "guide")
        throw UsageError("--brdf expects ours or guide, got " + quote(brdf, 120, '\''));
    s.shading.guideBrdf = brdf == "guide";
    const std::string geometry = options.value("--geometry", "schlick-ggx");
    const char* geometries[] = {"schlick-ggx", "smith-ggx", "height-correlated"};
    s.shading.geometry =
        uint32_t(std::find(std::begin(geometries), std::end(geometries), geometry) - std::begin(geometries));
    if (s.shading.geometry == 3)
        throw UsageError("--geometry expects schlick-ggx, smith-ggx or height-correlated, got " +
                         quote(geometry, 120, '\''));
    const std::string fresnel = options.value("--fresnel", "schlick");
    if (fresnel != "schlick" && fresnel != "exact")
        throw UsageError("--fresnel expects schlick or exact, got " + quote(fresnel, 120, '\''));
    s.shading.fresnel = fresnel == "exact" ? 1u : 0u;
    s.msaaExact = options.has("--msaa");
    s.msaa = options.uintValue("--msaa", preset.msaa, 1, 64);
    s.sampleShading = options.has("--sample-shading");
    s.countFragments = options.has("--count-fragments");
    s.uber = options.has("--uber");
    const std::string precision = options.value("--shading-precision", "fp32");
    if (precision != "fp32" && precision != "fp16")
        throw UsageError("--shading-precision expects fp32 or fp16, got " + quote(precision, 120, '\''));
    s.halfShading = precision == "fp16";
    s.precise = options.has("--precise");
    s.sampleInputs = options.has("--sample-inputs");
    s.dynamicRendering = options.has("--dynamic-rendering");
    s.ibl.irradianceSamples = options.uintValue("--irradiance-samples", preset.irradianceSamples, 1, 1u << 16);
    s.ibl.prefilterSamples = options.uintValue("--prefilter-samples", preset.prefilterSamples, 1, 1u << 16);
    s.ibl.lutSamples = options.uintValue("--lut-samples", preset.lutSamples, 1, 1u << 16);
    s.ibl.prefilterWidth = options.uintValue("--prefilter-width", s.ibl.prefilterWidth, 16, 4096);
    return s;
}

// Where settings.quality stands in kQualities (its size for none).
size_t presetIndex(const PbrSettings& settings) {
    size_t i = 0;
    while (i < std::size(kQualities) && settings.quality != kQualities[i].name) ++i;
    return i;
}

PbrSettings nextQuality(PbrSettings settings) {
    const size_t i = presetIndex(settings);
    applyPreset(settings, kQualities[i < std::size(kQualities) ? (i + 1) % std::size(kQualities) : 0]);
    return settings;
}

PbrSettings ownPreset(PbrSettings settings) {
    if (const size_t i = presetIndex(settings); i < std::size(kQualities)) applyPreset(settings, kQualities[i]);
    return settings;
}

DeviceRequirements pbrDeviceRequirements(const PbrSettings& settings) {
    DeviceRequirements needs{.requiredFeatures = {Feature::Synchronization2},
                             .optionalFeatures = {Feature::SamplerAnisotropy, Feature::SampleRateShading,
                                                  Feature::ShaderFloat16, Feature::PipelineStatisticsQuery}};
    if (settings.dynamicRendering) needs.requiredFeatures.push_back(Feature::DynamicRendering);
    return needs;
}

Scene loadPbrScene(const Options& options, const SceneExtension* extension, const std::string& defaultScene) {
    const std::string pbrDefault = buildDirectory() + "/assets/scenes/default.json";
    if (!options.scene.empty() && options.has("--model")) throw UsageError("--scene and --model exclude each other");
    Scene scene = options.has("--model") ? modelScene(pbrDefault, options.value("--model", ""))
                                         : loadScene(!options.scene.empty() ? options.scene
                                                     : defaultScene.empty() ? pbrDefault
                                                                            : defaultScene,
                                                     extension);
    for (const PbrMaterial& m : scene.materials) // the one rule, whatever file a material came from
        if (const std::string problem = materialProblem(m); !problem.empty())
            throw Error("scene " + printable(scene.file, 300) + ": material " + quote(m.name) + ": " + problem);
    if (options.has("--tonemap")) scene.toneMap = parseToneMap(options.value("--tonemap", ""));
    if (options.has("--exposure")) {
        const std::optional<double> x = parseDouble(options.value("--exposure", ""));
        if (!x || !(*x >= 1e-6 && *x <= 1e6)) throw UsageError("--exposure expects a number from 1e-6 to 1e6");
        scene.exposure = float(*x);
    }
    if (options.has("--max-lights")) keepStrongestLights(scene, options.uintValue("--max-lights", 0, 0, 1u << 20));
    if (options.has("--background")) {
        const std::string b = options.value("--background", "");
        if (b != "environment" && b != "color")
            throw UsageError("--background expects environment or color, got " + quote(b, 120, '\''));
        if (b == "environment" && !scene.environment)
            throw UsageError("--background environment: the scene has no environment");
        scene.environmentBackground = b == "environment";
    }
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
    return "scene " + printable(scene.file, 300) + ": " + std::to_string(scene.objects.size()) + " objects, " +
           std::to_string(scene.meshes.size()) + " meshes (" + std::to_string(triangles) + " triangles), " +
           std::to_string(scene.materials.size()) + " materials, " + std::to_string(scene.images.size()) + " images, " +
           std::to_string(scene.lights.size()) + " lights, " +
           (scene.environment ? (scene.environment->image.empty() ? "a constant environment" : "an environment image")
                              : "ambient light");
}

} // namespace vkt
