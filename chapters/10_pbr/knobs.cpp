// support: safe to skip on a first read. Chapter 10's knobs at run time (renderer.hpp): keys in
// the window that change the exposure, the tone map, the sample count and the quality preset
// while the program runs, each rebuilding only what depends on it, and what the committed
// accuracy data measured for each setting (bench/results/2026-12-25-h100/accuracy10 and
// accuracy11, copied into the build's assets/accuracy/).
#include "renderer.hpp"

#include "app.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace vkt {

namespace {

// One row of an accuracy CSV: the setting's mean CIEDE2000 from the knob's reference, the timed
// pass's median, and the device that measured them.
struct Measured {
    std::string deltaE, physical, physicalUnit, passMs, pass, reference, device;
};

std::vector<std::string> csvFields(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string f;
    while (std::getline(in, f, ',')) fields.push_back(f);
    return fields;
}

// The row of `setting` in assets/accuracy/FILE, if the file and the row are there (a build without
// the data shows none).
std::optional<Measured> measured(const std::string& file, const std::string& setting) {
    std::ifstream in(buildDirectory() + "/assets/accuracy/" + file);
    std::string line;
    if (!std::getline(in, line)) return std::nullopt;
    const std::vector<std::string> header = csvFields(line);
    const auto column = [&](const char* name) {
        return size_t(std::find(header.begin(), header.end(), name) - header.begin());
    };
    const size_t s = column("setting"), de = column("de00_mean"), phys = column("physical"),
                 unit = column("physical_unit"), ms = column("time_ms_median"), pass = column("time_pass"),
                 ref = column("reference"), dev = column("device");
    while (std::getline(in, line)) {
        const std::vector<std::string> f = csvFields(line);
        const auto at = [&](size_t i) { return i < f.size() ? f[i] : std::string(); };
        if (at(s) == setting) return Measured{at(de), at(phys), at(unit), at(ms), at(pass), at(ref), at(dev)};
    }
    return std::nullopt;
}

// Whether two settings of the environment light take as many samples in each of its maps.
bool sameSampleCounts(const IblSettings& a, const IblSettings& b) {
    return a.irradianceSamples == b.irradianceSamples && a.prefilterSamples == b.prefilterSamples &&
           a.lutSamples == b.lutSamples;
}

} // namespace

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string measuredSetting(const std::string& file, const std::string& setting) {
    const std::optional<Measured> m = measured(file, setting);
    if (!m || m->passMs.empty()) return "";
    // Two short lines under the setting's, to fit the overlay's panel.
    char error[160] = "", time[160];
    if (!m->deltaE.empty())
        std::snprintf(error, sizeof error, "\n    dE00 %.2f vs %s", std::stod(m->deltaE), m->reference.c_str());
    else if (!m->physical.empty())
        std::snprintf(error, sizeof error, "\n    %s %.2g vs %s", m->physicalUnit.c_str(), std::stod(m->physical),
                      m->reference.c_str());
    std::snprintf(time, sizeof time, "\n    %s %.4f ms on %s", m->pass.c_str(), std::stod(m->passMs),
                  m->device.c_str());
    return std::string(error) + time;
}

KnobTurn PbrRenderer::turnKnobs() {
    if (!app_.window) return KnobTurn::None;
    GlfwWindow& w = app_.window->glfw;
    KnobTurn turned = KnobTurn::None;
    // Exposure: a push constant of the tone-map pass, read every frame; nothing is rebuilt.
    for (const auto& [keys, factor] : {std::pair(std::array{GLFW_KEY_EQUAL, GLFW_KEY_KP_ADD}, 1.4142135f),
                                       std::pair(std::array{GLFW_KEY_MINUS, GLFW_KEY_KP_SUBTRACT}, 0.70710677f)})
        for (const int key : keys)
            if (w.takePressed(key)) {
                scene_.exposure = std::clamp(scene_.exposure * factor, 1e-6f, 1e6f);
                std::printf("knob: exposure %.9g (+/-): nothing rebuilt\n", double(scene_.exposure));
                if (turned == KnobTurn::None) turned = KnobTurn::Setting;
            }
    // The tone map: the specialization constant of the tone-map pipeline, which alone is rebuilt.
    if (w.takePressed(GLFW_KEY_T)) {
        const auto start = std::chrono::steady_clock::now();
        loop_.waitIdle(); // no frame in flight may still use the old pipeline
        scene_.toneMap = ToneMap((int(scene_.toneMap) + 1) % (int(ToneMap::AcesReference) + 1));
        createTonemapPipeline();
        std::printf("knob: tone map %s (T): the tone-map pipeline rebuilt in %.1f ms\n", toneMapName(scene_.toneMap),
                    msSince(start));
        turned = KnobTurn::Plan;
    }
    // The sample count: the next one the device offers (after the largest, 1). The HDR pass, its
    // images and every pipeline drawn in it depend on it; the meshes, textures, environment maps
    // and the materials' and frames' descriptors do not, and stay.
    const bool perSample = settings_.sampleShading || settings_.sampleInputs; // these need more than 1
    if (w.takePressed(GLFW_KEY_M)) {
        uint32_t next = msaa_;
        do next = next >= 64 ? 1 : next * 2;
        while (!(offeredCounts() & next) || (perSample && next == 1));
        const auto start = std::chrono::steady_clock::now();
        loop_.waitIdle();
        msaa_ = next;
        rebuildHdrPass();
        std::printf("knob: MSAA %ux (M): the HDR pass, its images and the scene's pipelines rebuilt in %.1f ms\n",
                    msaa_, msSince(start));
        turned = KnobTurn::Plan;
    }
    // The quality preset: the next one, with all its values (its sample count as the device
    // offers it; with --sample-shading or --sample-inputs, only presets above 1 sample). New
    // environment sample counts rebuild the environment maps and point the frames' sets (and the
    // background's) at them; a new HDR format or sample count rebuilds what M rebuilds.
    if (w.takePressed(GLFW_KEY_Q)) {
        PbrSettings next = nextQuality(settings_);
        while (perSample && offeredSamples(next.msaa) == 1) next = nextQuality(next);
        const auto start = std::chrono::steady_clock::now();
        loop_.waitIdle();
        const bool maps = radiance_ && !sameSampleCounts(settings_.ibl, next.ibl);
        const bool target = next.hdr != settings_.hdr || offeredSamples(next.msaa) != msaa_;
        settings_ = next;
        std::string rebuilt;
        if (maps) {
            createEnvironment(); // prints the maps' build times
            writeFrameSets();
            if (backgroundPipeline_.handle != VK_NULL_HANDLE && !target)
                writeSamplerDescriptor(device_, backgroundSet_, 0, ibl_.environment.view, environmentSampler_);
            rebuilt = "the environment maps and the frames' descriptor sets";
        }
        if (target) {
            msaa_ = offeredSamples(settings_.msaa);
            rebuildHdrPass();
            rebuilt += std::string(rebuilt.empty() ? "" : ", ") + "the HDR pass, its images and the scene's pipelines";
        }
        std::printf("knob: quality %s (Q): HDR %s, MSAA %ux, environment samples %u/%u/%u; %s in %.1f ms\n",
                    settings_.quality.c_str(), settings_.hdr == VK_FORMAT_R16G16B16A16_SFLOAT ? "rgba16f" : "rgba32f",
                    msaa_, next.ibl.irradianceSamples, next.ibl.prefilterSamples, next.ibl.lutSamples,
                    rebuilt.empty() ? "nothing" : (rebuilt + " rebuilt").c_str(), msSince(start));
        turned = KnobTurn::Plan;
    }
    std::fflush(stdout);
    return turned;
}

// After the sample count or the HDR format changed (the GPU idle): the HDR pass and what depends
// on either. The background's pipeline and its set are made again with the scene's pipelines, the
// tone map's set is pointed at the new HDR image when it is made (at the next frame's begin, as
// after a resize), and the float read-back starts again in the new format.
void PbrRenderer::rebuildHdrPass() {
    samples_ = VkSampleCountFlagBits(msaa_);
    plan_ = makePlan(scene_, msaa_);
    draws_.clear();
    pipelines_.clear();
    backgroundPipeline_ = {};
    msaaImage_ = {};
    depthImage_ = {};
    lastFloatSlot_.reset();
    createHdrPass();
    createScenePipelines();
}

std::string PbrRenderer::knobReport() const {
    const std::string msaa = std::to_string(msaa_) + "x";
    std::string report = "knobs (the data: bench/results/2026-12-25-h100/accuracy10)\n";
    char exposure[64];
    std::snprintf(exposure, sizeof exposure, "  exposure %.3g (+/-)\n", double(scene_.exposure));
    report += exposure;
    report += std::string("  tone map ") + toneMapName(scene_.toneMap) + " (T)" +
              measuredSetting("tone_map.csv", toneMapName(scene_.toneMap)) + "\n";
    report += "  MSAA " + msaa + " (M)" + measuredSetting("pbr_msaa.csv", msaa) + "\n";
    // The preset's data, and whether a flag or M has changed one of its values since.
    const PbrSettings preset = ownPreset(settings_);
    const bool changed = preset.hdr != settings_.hdr || offeredSamples(preset.msaa) != msaa_ ||
                         !sameSampleCounts(preset.ibl, settings_.ibl);
    report += "  quality " + settings_.quality + " (Q)" + (changed ? ", since changed" : "") +
              measuredSetting("quality_presets.csv", settings_.quality) + "\n";
    return report;
}

std::string PbrRenderer::planReport() const {
    PbrSettings now = settings_;
    now.msaa = msaa_; // what the MSAA knob chose, which the device offers
    now.msaaExact = true;
    return pbrPlanReport(scene_, now, shaderDir_);
}

} // namespace vkt
