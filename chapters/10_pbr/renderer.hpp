// Chapter 10: the physically based renderer as one object. It owns what drawing a scene needs (the
// environment light's maps, textures, descriptor sets, one pipeline per variant of the effects
// plan, the HDR target and the tone-map pass) and records a frame: the HDR pass, the tone map, and
// the HDR read-back for --output-float. Chapter 10's main.cpp drives it alone; chapter 11 adds its
// particles inside the HDR pass through `record`'s hook.
#pragma once

#include "buffers.hpp"
#include "depth.hpp"
#include "effects.hpp"
#include "environment.hpp"
#include "orbit_camera.hpp"
#include "pass_target.hpp"
#include "pass_timer.hpp"
#include "pipeline.hpp"
#include "pipeline_cache.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "scene.hpp"
#include "setup.hpp"
#include "shader.hpp"
#include "shared.h"
#include "texture.hpp"

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vkt {

// The command-line flags of the renderer, which chapter 11 offers too. (A function, not a global:
// a chapter's own static ChapterInfo is built from it, and statics of two files have no order.)
std::vector<ExtraFlag> pbrFlags();

// The depth test of the HDR pass, for every pipeline drawn in it (chapter 11's particles too):
// reverse-Z, as chapter 09 teaches it (near 1, far 0, GREATER, cleared to 0), for the precision
// floating point gives far from the camera.
inline constexpr DepthMode kPbrDepth{.reverseZ = true};

// What the flags ask of the renderer (defaults: the "medium" quality preset).
struct PbrSettings {
    std::string quality = "medium"; // --quality: the preset the values below started from
    VkFormat hdr = VK_FORMAT_R16G16B16A16_SFLOAT;
    uint32_t msaa = 1;      // asked for: exactly with --msaa, else the largest offered up to it
    bool msaaExact = false; // --msaa given
    bool sampleShading = false;
    bool countFragments = false; // --count-fragments
    ShadingModel shading;        // --show, --brdf, --geometry, --fresnel
    bool uber = false;
    bool halfShading = false;      // --shading-precision fp16: the lights' BRDF in float16_t
    bool precise = false;          // --precise: the light sum without fused operations
    bool sampleInputs = false;     // --sample-inputs: inputs interpolated at each sample (per-sample shading)
    bool dynamicRendering = false; // --dynamic-rendering: both passes with dynamic rendering (chapter 04)
    IblSettings ibl;
};
// The fragment shader's SPIR-V for those settings: pbr.frag built with or without PBR_HALF,
// PBR_PRECISE and PBR_SAMPLE_INPUTS (types and qualifiers, which specialization constants cannot
// change).
std::string pbrFragmentFile(const PbrSettings& settings);
PbrSettings pbrSettings(const Options& options); // vkt::UsageError for a bad value
// The --quality preset after `settings.quality` ("reference" is followed by "low"), applied as
// --quality applies it with no flag overriding it: its HDR format, its sample count (the largest
// the device offers up to it) and its environment sample counts. The quality knob's step.
PbrSettings nextQuality(PbrSettings settings);
// `settings` with its own preset's values again, as --quality gives them with no flag overriding
// them: what the quality knob's data describes.
PbrSettings ownPreset(PbrSettings settings);
// What the renderer asks of the device: synchronization 2, dynamic rendering when the settings
// ask for it, and the optional features that settings may use (anisotropy, sample shading,
// float16 shading, the fragment count).
DeviceRequirements pbrDeviceRequirements(const PbrSettings& settings);

// The scene the command line names: --scene, --model (alone in chapter 10's default scene's
// light) or `defaultScene` (empty: chapter 10's), with --tonemap, --exposure and --max-lights applied.
// `extension` reads a later chapter's part.
Scene loadPbrScene(const Options& options, const SceneExtension* extension = nullptr,
                   const std::string& defaultScene = "");

// --max-lights N: keeps the N lights with the most irradiance arriving at the centre of the
// objects' positions (a directional light's irradiance, or intensity times luminance of its colour
// over distance squared, with the shader's 1 cm floor), in the scene's order. A light-count budget
// as renderers apply it per object or tile, here for the whole scene: what the lights left out
// cost in error is measured in docs/accuracy-cost.md.
void keepStrongestLights(Scene& scene, uint32_t n);

// The renderer's side of --print-plan: the plan and what each variant's shaders keep.
std::string pbrPlanReport(const Scene& scene, const PbrSettings& settings, const std::string& shaderDir);

// A one-line summary of the scene for the program's output.
std::string sceneSummary(const Scene& scene);

// What the committed accuracy data (the build's assets/accuracy/FILE, a CSV of
// bench/accuracy_cost.py) measured for `setting`, as the knobs show it: a line with the error from
// the knob's reference, and one with the pass's GPU time and the device, each after a line break;
// empty where the data has no such row.
std::string measuredSetting(const std::string& file, const std::string& setting);
// The milliseconds since `start`, as the knobs print how long a rebuild took.
double msSince(std::chrono::steady_clock::time_point start);

// What a key of chapter 10's knobs changed: nothing, a setting outside the plan (the exposure),
// or the plan (the tone map, the sample count).
enum class KnobTurn { None, Setting, Plan };

class PbrRenderer {
  public:
    // Builds everything; `scene` must outlive the renderer (its meshes and materials are drawn).
    PbrRenderer(RenderApp& app, Scene& scene, const PbrSettings& settings, const std::string& shaderDir);
    PbrRenderer(const PbrRenderer&) = delete;
    PbrRenderer& operator=(const PbrRenderer&) = delete;
    ~PbrRenderer();

    // Inside the HDR pass, after the scene's draws: a later chapter's draws (chapter 11's
    // particles), with the pass, its sample count and the frame's camera.
    struct PassContext {
        VkCommandBuffer cmd;
        VkSampleCountFlagBits samples;
        const shared::PbrFrame& camera;
        VkExtent2D extent;
    };
    using Hook = std::function<void(const PassContext&)>;

    // Before a frame's passes: a drag, the wheel or R in the window steers the camera around the
    // scene camera's target (chapter 09's orbit_camera.hpp); --camera-orbit starts it there.
    void steer(const Frame& frame);
    // Chapter 10's knobs, in a window (knobs.cpp: support): + and - scale the exposure (a push
    // constant: nothing is rebuilt), T takes the next tone map (its pipeline is rebuilt), M the
    // next sample count the device offers (the HDR pass, its images and the scene's pipelines),
    // Q the next quality preset (what of those and of the environment maps its values change).
    // Which turned (the plan changes with T, M and Q); what it rebuilt is printed. Chapter 11's
    // particles are drawn with pipelines of their own in the HDR pass, so chapter 11 turns none.
    KnobTurn turnKnobs();
    // What the knobs are set to, with what the committed accuracy data measured for each setting,
    // and the plan as --print-plan prints it for the sample count in use.
    std::string knobReport() const;
    std::string planReport() const;

    // One frame's passes, in order (chapter 10's main.cpp records them one by one):
    // pass 1 shades the scene into the HDR image (`inside` records more draws in the same pass:
    // chapter 11's particles); pass 2 tone-maps it into the frame's image; then the HDR image's
    // read-back when --output-float asked for it.
    void recordHdrPass(const Frame& frame, const Hook& inside = {});
    void recordTonemapPass(const Frame& frame);
    // Inside the HDR pass, after the opaque draws: the environment where nothing was drawn.
    void recordBackground(const Frame& frame, const shared::PbrFrame& camera);
    void recordFloatReadback(const Frame& frame);
    // All three, and how they leave the frame's image (chapter 11).
    ImageState record(const Frame& frame, const Hook& insideHdrPass = {});
    // After the loop: the last frame's HDR image, linear and before the tone map, as the file
    // --output-float asked for (none when it did not).
    std::vector<OutputFile> outputs();
    // After the loop: the last frame's fragment shader invocations in the HDR pass, when
    // --count-fragments asked for them.
    std::optional<uint64_t> fragmentInvocations();

    const PassTarget& hdrPass() const { return *hdr_; } // what a pipeline drawn inside it is made for
    VkSampleCountFlagBits samples() const { return samples_; }
    VkPipelineCache pipelineCache() const { return cache_.handle; }
    VkFormat depthFormat() const { return depthFormat_; }

  private:
    // A variant's pipeline and its layout. Its shader modules are gone once the pipeline exists: a
    // pipeline keeps what it needs of them, and no variant is rebuilt.
    struct Built {
        PipelineLayout layout;
        Pipeline pipeline;
    };
    struct Draw {
        size_t object;
        const PbrSubmesh* part;
        int material;
        const Built* built;
    };
    const Texture& textureFor(int image, bool srgb);
    uint32_t materialTextureBits(const PbrMaterial& m) const;
    const Built& pipelineFor(const PbrMaterial& m, uint32_t variant);
    void createEnvironment();
    VkSampleCountFlags offeredCounts() const; // the counts both the HDR colour and depth may have
    uint32_t offeredSamples(uint32_t asked) const;
    void createDescriptors();
    void writeFrameSets();
    void createHdrPass();
    void rebuildHdrPass();  // the knobs: the HDR pass, its images and the pipelines drawn in it
    void createPipelines(); // the three below, and the tone map's layout
    void createScenePipelines();
    void createTonemapPipeline();
    void createBackgroundPipeline();
    shared::PbrFrame camera(VkExtent2D extent) const;

    RenderApp& app_;
    FrameLoop& loop_;
    const VkDevice device_;
    Submitter submitter_; // the uploads of meshes, textures and lights, and the environment's precompute
    Scene& scene_;
    PbrSettings settings_; // the quality knob changes its preset's values
    const std::string shaderDir_;
    int defaultMaterial_ = 0;
    Plan plan_;
    uint32_t msaa_ = 1;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    SpirvShader vertexCode_, fragmentCode_, fullscreenCode_, tonemapCode_;
    SpirvShader backgroundVertexCode_, backgroundFragmentCode_; // scene "background": "environment"
    std::optional<FloatImage> radiance_;
    Ibl ibl_;
    VkFormat depthFormat_ = VK_FORMAT_UNDEFINED;
    OrbitCamera orbit_; // around the scene camera's target
    std::optional<PassTarget> hdr_, tonemap_;
    uint32_t maxLevels_ = 1;
    std::map<std::pair<int, bool>, Texture> textures_; // (image, sRGB) -> texture
    Texture white_, flatNormal_;
    Sampler materialSampler_, environmentSampler_, lutSampler_, hdrSampler_;
    std::vector<VkDescriptorSetLayoutBinding> frameBindings_;
    DescriptorSetLayout frameLayout_;
    DescriptorPool framePool_;
    std::vector<Buffer> uniforms_;
    Buffer lights_;
    std::vector<VkDescriptorSet> frameSets_;
    DescriptorPool materialPool_;
    std::map<uint32_t, DescriptorSetLayout> materialLayouts_;
    std::vector<VkDescriptorSet> materialSets_;
    VkPushConstantRange pushRange_{};
    PipelineCache cache_;
    std::map<std::pair<uint32_t, uint32_t>, Built> pipelines_; // (variant or blend/cull state, texture bits)
    std::vector<Draw> draws_;
    DescriptorSetLayout tonemapSetLayout_;
    DescriptorPool tonemapPool_;
    VkDescriptorSet tonemapSet_ = VK_NULL_HANDLE;
    PipelineLayout tonemapLayout_;
    Pipeline tonemapPipeline_;
    DescriptorSetLayout backgroundSetLayout_;
    DescriptorPool backgroundPool_;
    VkDescriptorSet backgroundSet_ = VK_NULL_HANDLE;
    PipelineLayout backgroundLayout_;
    Pipeline backgroundPipeline_; // none unless the scene draws its environment
    Image hdrImage_, msaaImage_, depthImage_;
    std::vector<GpuMesh> meshes_;
    uint32_t texelBytes_ = 8;
    float hdrMax_ = 65504.0f;
    std::vector<Buffer> floatReadback_;
    std::vector<VkExtent2D> floatExtent_;
    std::optional<uint32_t> lastFloatSlot_;
    std::vector<QueryPool> fragmentQueries_; // --count-fragments: one per frame in flight
    std::optional<uint32_t> lastQuerySlot_;
};

} // namespace vkt
