#include "environment.hpp"

#include "app.hpp"
#include "barriers.hpp"
#include "check.hpp"
#include "descriptors.hpp"
#include "device.hpp"
#include "pass_timer.hpp"
#include "shader.hpp"
#include "shared.h"
#include "untrusted.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <sstream>

namespace vkt {

namespace {

constexpr VkFormat kFloatFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

// The environment image with its mip chain, and level 0's texels from `radiance` in a staging
// buffer (RGBA float, as the image stores them). A large map takes a while to convert, so a
// signal is looked for every 2^20 texels.
Image createEnvironment(const Device& device, const FloatImage& radiance, uint32_t levels, Buffer& staging) {
    Image image =
        createImage2D(device, {radiance.width, radiance.height}, kFloatFormat,
                      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                      VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, levels);
    const size_t texels = size_t(radiance.width) * radiance.height;
    staging = createBuffer(device, texels * 16, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    auto* dst = static_cast<float*>(staging.mapped);
    for (size_t i = 0; i < texels; ++i) {
        if (i % (size_t(1) << 20) == 0) throwIfStopRequested();
        for (size_t c = 0; c < 3; ++c) dst[i * 4 + c] = radiance.rgb[i * 3 + c];
        dst[i * 4 + 3] = 1.0f;
    }
    return image;
}

} // namespace

//> full-barrier
void fullBarrier(VkCommandBuffer cmd) {
    const VkMemoryBarrier2 all{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                               .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                               .srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT,
                               .dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                               .dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT};
    const VkDependencyInfo dep{
        .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &all};
    vkCmdPipelineBarrier2(cmd, &dep);
}
//< full-barrier

Ibl buildIbl(Submitter& submitter, const FloatImage& radiance, const IblSettings& settings,
             const std::string& shaderDir) {
    const Device& device = submitter.device;
    const VkDevice dev = device.handle;
    Ibl ibl;
    ibl.levels = std::max(1u, settings.prefilterLevels);
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    ibl.irradiance = createImage2D(device, {64, 32}, kFloatFormat, usage);
    const uint32_t w0 = std::max(settings.prefilterWidth, 1u << (ibl.levels - 1));
    ibl.prefiltered = createImage2D(device, {w0, std::max(w0 / 2, 1u)}, kFloatFormat, usage, VK_SAMPLE_COUNT_1_BIT,
                                    VK_IMAGE_ASPECT_COLOR_BIT, ibl.levels);
    ibl.brdfLut = createImage2D(device, {128, 128}, kFloatFormat, usage);
    const uint32_t envLevels = mipLevelCount({radiance.width, radiance.height});

    const SpirvShader code = loadSpirv(shaderDir + "/ibl.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT);
    const ShaderModule module = createShaderModule(dev, code);
    const std::vector<VkDescriptorSetLayoutBinding> bindings = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    const DescriptorSetLayout setLayout = createSetLayout(dev, bindings);
    const uint32_t passes = (envLevels - 1) + 2 + ibl.levels; // downsamples, irradiance, table, prefiltered levels
    const DescriptorPool pool = createPoolFor(dev, bindings, passes);
    const std::vector<VkDescriptorSet> sets = allocateSets(dev, pool, setLayout, passes);
    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(shared::IblPush)};
    const PipelineLayout layout = createPipelineLayout(dev, {setLayout}, {range});
    Pipeline pipelines[4];
    for (int mode = 0; mode < 4; ++mode) {
        Specialization constants;
        constants.set(0, int32_t(mode));
        pipelines[mode] = createComputePipeline(dev, module, layout, &constants);
    }
    // Linear filtering between texels and levels, wrapping around in u (longitude), clamped in v
    // (the poles).
    const Sampler sampler =
        createSampler(device, {.mipLevels = envLevels, .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});

    Buffer staging;
    std::vector<ImageView> views;
    auto view = [&](VkImage image, uint32_t level, uint32_t count) {
        const VkImageViewCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                         .image = image,
                                         .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                         .format = kFloatFormat,
                                         .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, count, 0, 1}};
        views.emplace_back(dev);
        VK_CHECK(vkCreateImageView(dev, &info, nullptr, &views.back().handle));
        return views.back().handle;
    };
    uint32_t nextSet = 0;
    //> ibl-set
    // A set for one use of ibl.comp: `source` (GENERAL) is read, `target` written.
    auto setFor = [&](VkImageView source, VkImageView target) {
        const VkDescriptorSet set = sets[nextSet++];
        const VkDescriptorImageInfo in{sampler.handle, source, VK_IMAGE_LAYOUT_GENERAL};
        const VkDescriptorImageInfo out{VK_NULL_HANDLE, target, VK_IMAGE_LAYOUT_GENERAL};
        const VkWriteDescriptorSet writes[2] = {{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                                 .dstSet = set,
                                                 .dstBinding = 0,
                                                 .descriptorCount = 1,
                                                 .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                 .pImageInfo = &in},
                                                {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                                 .dstSet = set,
                                                 .dstBinding = 1,
                                                 .descriptorCount = 1,
                                                 .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                                 .pImageInfo = &out}};
        vkUpdateDescriptorSets(dev, 2, writes, 0, nullptr);
        return set;
    };
    //< ibl-set
    // One dispatch of ibl.comp's `mode` with `set`, over the texels `tile` of an `extent` output.
    auto dispatch = [&](VkCommandBuffer cmd, int mode, VkDescriptorSet set, VkExtent2D extent, uint32_t samples,
                        float roughness, VkRect2D tile) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines[mode]);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
        const shared::IblPush push{std::max(samples, 1u),  roughness,       extent.width, extent.height,
                                   radiance.width,         radiance.height, envLevels,    uint32_t(tile.offset.y),
                                   uint32_t(tile.offset.x)};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
        vkCmdDispatch(cmd, (tile.extent.width + 7) / 8, (tile.extent.height + 7) / 8, 1);
    };

    const ImageState written{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                             VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    const ImageState read{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    // The work as a list of submissions, each waited for, with a look for a signal before each:
    // with a large environment or high sample counts the passes take seconds, and a stop should
    // not wait for all of them. A pass of many samples is cut into tiles, each at most
    // kSamplesPerSubmission evaluations (about 0.15 s on lavapipe with two cores): bands of whole
    // rows, or where eight rows (one workgroup's height) are more than that, bands of eight rows cut
    // into columns. Barriers order the submissions as they would order commands within one.
    constexpr uint64_t kSamplesPerSubmission = uint64_t(1) << 23;
    struct Submission {
        std::function<void(VkCommandBuffer)> record;
        int timedPass; // 0 irradiance, 1 BRDF table, 2 prefiltered; -1 untimed
    };
    std::vector<Submission> work;
    // Level 0 copied in bands of rows of at most 32 MiB each, then left in GENERAL for ibl.comp.
    ibl.environment = createEnvironment(device, radiance, envLevels, staging);
    const ImageState copyDst{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT};
    const VkImageSubresourceRange chain{VK_IMAGE_ASPECT_COLOR_BIT, 0, envLevels, 0, 1};
    const uint32_t copyRows = std::max(1u, uint32_t((uint64_t(32) << 20) / (uint64_t(radiance.width) * 16)));
    for (uint32_t y = 0; y < radiance.height; y += copyRows)
        work.push_back(
            {[&, y](VkCommandBuffer cmd) {
                 if (y == 0) imageBarrier(cmd, ibl.environment.handle, {}, copyDst, chain);
                 const uint32_t rows = std::min(copyRows, radiance.height - y);
                 const VkBufferImageCopy region{.bufferOffset = VkDeviceSize(y) * radiance.width * 16,
                                                .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                                .imageOffset = {0, int32_t(y), 0},
                                                .imageExtent = {radiance.width, rows, 1}};
                 vkCmdCopyBufferToImage(cmd, staging.handle, ibl.environment.handle,
                                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
                 if (y + rows < radiance.height) return;
                 imageBarrier(cmd, ibl.environment.handle, copyDst,
                              {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                              chain);
                 for (const Image* out : {&ibl.irradiance, &ibl.brdfLut, &ibl.prefiltered})
                     imageBarrier(cmd, out->handle, {}, written, {VK_IMAGE_ASPECT_COLOR_BIT, 0, out->mipLevels, 0, 1});
             },
             -1});
    // The environment's mip chain, each level from the one above once that one is written.
    for (uint32_t l = 1; l < envLevels; ++l)
        work.push_back(
            {[&, l](VkCommandBuffer cmd) {
                 const VkDescriptorSet set =
                     setFor(view(ibl.environment.handle, l - 1, 1), view(ibl.environment.handle, l, 1));
                 const VkExtent2D extent{std::max(radiance.width >> l, 1u), std::max(radiance.height >> l, 1u)};
                 dispatch(cmd, 3, set, extent, 1, 0.0f, {{0, 0}, extent});
                 imageBarrier(cmd, ibl.environment.handle, written, read, {VK_IMAGE_ASPECT_COLOR_BIT, l, 1, 0, 1});
             },
             -1});
    // The three passes read the whole chain, so its view is made once the chain exists.
    VkImageView whole = VK_NULL_HANDLE;
    auto banded = [&](int mode, int timedPass, const Image* target, uint32_t level, uint32_t samples, float roughness) {
        const VkExtent2D extent{std::max(target->extent.width >> level, 1u),
                                std::max(target->extent.height >> level, 1u)};
        // Multiples of 8, the workgroup's size, so that no tile's groups reach into the next; 8
        // columns of 8 rows at the most samples (2^16) are 2^22 evaluations, within the budget.
        // A tile's texels are computed as in one dispatch: the image is the same however it is cut.
        const uint64_t perTexel = std::max(samples, 1u), perRow = uint64_t(extent.width) * perTexel;
        const uint32_t rows =
            uint32_t(std::min<uint64_t>(std::max<uint64_t>(kSamplesPerSubmission / perRow / 8 * 8, 8), extent.height));
        const uint32_t columns = uint32_t(
            std::min<uint64_t>(std::max<uint64_t>(kSamplesPerSubmission / (perTexel * rows) / 8 * 8, 8), extent.width));
        auto set = std::make_shared<VkDescriptorSet>(VK_NULL_HANDLE);
        for (uint32_t y = 0; y < extent.height; y += rows)
            for (uint32_t x = 0; x < extent.width; x += columns) {
                const VkRect2D tile{{int32_t(x), int32_t(y)},
                                    {std::min(columns, extent.width - x), std::min(rows, extent.height - y)}};
                work.push_back({[&, mode, target, level, samples, roughness, extent, tile, set](VkCommandBuffer cmd) {
                                    if (whole == VK_NULL_HANDLE) whole = view(ibl.environment.handle, 0, envLevels);
                                    if (*set == VK_NULL_HANDLE) *set = setFor(whole, view(target->handle, level, 1));
                                    dispatch(cmd, mode, *set, extent, samples, roughness, tile);
                                },
                                timedPass});
            }
    };
    banded(0, 0, &ibl.irradiance, 0, settings.irradianceSamples, 0.0f);
    banded(2, 1, &ibl.brdfLut, 0, settings.lutSamples, 0.0f);
    for (uint32_t l = 0; l < ibl.levels; ++l)
        banded(1, 2, &ibl.prefiltered, l, settings.prefilterSamples,
               ibl.levels == 1 ? 0.0f : float(l) / float(ibl.levels - 1));
    work.push_back(
        {[&](VkCommandBuffer cmd) {
             // Every pass wrote its own image or level; the fragment shader samples them all.
             const ImageState sampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
             for (const Image* out : {&ibl.irradiance, &ibl.brdfLut, &ibl.prefiltered})
                 imageBarrier(cmd, out->handle, written, sampled, {VK_IMAGE_ASPECT_COLOR_BIT, 0, out->mipLevels, 0, 1});
             // And the environment itself, for a scene that draws it behind the objects.
             imageBarrier(cmd, ibl.environment.handle, read, sampled, {VK_IMAGE_ASPECT_COLOR_BIT, 0, envLevels, 0, 1});
         },
         -1});

    // GPU timestamps around each submission's work (chapter 03's PassTimer, its valid bits
    // masked): a pass's cost is the sum over its bands, so the host's waits between submissions
    // are not counted.
    const uint32_t family = device.families.graphics;
    PassTimer timer = PassTimer::available(device, family) ? PassTimer(device, family, 1) : PassTimer();
    double passMs[3] = {};
    const auto start = std::chrono::steady_clock::now();
    for (uint32_t i = 0; i < work.size(); ++i) {
        throwIfStopRequested();
        submitter.submitAndWait([&](VkCommandBuffer cmd) {
            timer.reset(cmd, i);
            // lavapipe writes a timestamp's value at its next flush, which a barrier causes: a
            // barrier on each side keeps the work between the two timestamps.
            timer.begin(cmd, "precompute");
            fullBarrier(cmd);
            work[i].record(cmd);
            fullBarrier(cmd);
            timer.end(cmd);
        });
        timer.collect([&](uint64_t, const char*, double ms) {
            if (work[i].timedPass >= 0) passMs[work[i].timedPass] += ms;
        });
    }
    ibl.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ibl.irradianceMs = passMs[0];
    ibl.tableMs = passMs[1];
    ibl.prefilterMs = passMs[2];
    return ibl;
}

Ibl placeholderIbl(Submitter& submitter) {
    const Device& device = submitter.device;
    Ibl ibl;
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    ibl.environment = createImage2D(device, {1, 1}, kFloatFormat, usage);
    ibl.irradiance = createImage2D(device, {1, 1}, kFloatFormat, usage);
    ibl.prefiltered = createImage2D(device, {1, 1}, kFloatFormat, usage);
    ibl.brdfLut = createImage2D(device, {1, 1}, kFloatFormat, usage);
    submitter.submitAndWait([&](VkCommandBuffer cmd) {
        const ImageState dst{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT};
        const VkClearColorValue black{};
        const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        for (const Image* i : {&ibl.environment, &ibl.irradiance, &ibl.prefiltered, &ibl.brdfLut}) {
            imageBarrier(cmd, i->handle, {}, dst);
            vkCmdClearColorImage(cmd, i->handle, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &all);
            imageBarrier(cmd, i->handle, dst,
                         {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        }
    });
    return ibl;
}

} // namespace vkt
