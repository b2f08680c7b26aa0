// Chapter 10: the environment light. An equirectangular radiance image (a Radiance .hdr file, or
// one constant colour) and what image-based lighting precomputes from it on the GPU: the
// irradiance map, the prefiltered specular levels and the BRDF table of the split sum.
#pragma once

#include "image_io.hpp"
#include "memory.hpp"
#include "texture.hpp"

#include <glm/glm.hpp>

#include <string>

namespace vkt {

class Device;

//> ibl-settings
// Sample counts of the precomputation: accuracy knobs (bench/accuracy_cost.py measures them;
// chapter 10's --quality presets set them, "medium" by default).
struct IblSettings {
    uint32_t irradianceSamples = 64;
    uint32_t prefilterSamples = 256;
    uint32_t lutSamples = 256;
    uint32_t prefilterWidth = 128; // level 0 is width x width/2; each level halves it
    uint32_t prefilterLevels = 5;  // roughness 0, 0.25, 0.5, 0.75, 1
};
//< ibl-settings

struct Ibl {
    Image environment; // RGBA32F radiance
    Image irradiance;  // RGBA32F, 64x32
    Image prefiltered; // RGBA32F, prefilterLevels mip levels
    Image brdfLut;     // RGBA32F, 128x128: (A, B) in red and green
    uint32_t levels = 1;
    double buildMs = 0;                                    // all of it, wall time (the upload, pipelines and passes)
    double irradianceMs = 0, tableMs = 0, prefilterMs = 0; // each pass's GPU time (timestamps)
};

// Every earlier command finished and its writes visible to every later command: timed work that
// must not overlap what comes before or after it (the precompute's passes here; chapter 11's
// --compare-bandwidth, bench/bandwidth). Far too coarse for ordinary synchronization.
void fullBarrier(VkCommandBuffer cmd);

// Uploads `radiance` and runs ibl.comp's three passes; every image ends in SHADER_READ_ONLY_OPTIMAL.
Ibl buildIbl(Submitter& submitter, const FloatImage& radiance, const IblSettings& settings,
             const std::string& shaderDir);

// 1x1 black images for the bindings of a scene without an environment (Vulkan has no null view here).
Ibl placeholderIbl(Submitter& submitter);

} // namespace vkt
