#include "particles.hpp"

#include "particle_access.hpp"

#include "barriers.hpp"
#include "check.hpp"
#include "effects.hpp"
#include "pipeline.hpp"
#include "shared.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace vkt {

namespace {

// Emitted light adds to what is there, weighted by the particle's alpha (its fade with age).
constexpr VkPipelineColorBlendAttachmentState kAdditive{.blendEnable = VK_TRUE,
                                                        .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
                                                        .dstColorBlendFactor = VK_BLEND_FACTOR_ONE,
                                                        .colorBlendOp = VK_BLEND_OP_ADD,
                                                        .srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
                                                        .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
                                                        .alphaBlendOp = VK_BLEND_OP_ADD,
                                                        .colorWriteMask =
                                                            VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                                            VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT};

std::string mib(VkDeviceSize bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
    return text;
}

constexpr uint32_t kComputePasses = 3; // timed on the compute queue: the update and the two copies

} // namespace

std::vector<shared::GpuEmitter> gpuEmitters(const ParticleScene& s, float step) {
    const std::vector<EmitterRange> ranges = emitterRanges(s);
    std::vector<shared::GpuEmitter> out;
    for (size_t i = 0; i < s.emitters.size(); ++i) {
        const Emitter& e = s.emitters[i];
        out.push_back({.position = {e.position, e.size},
                       .velocity = {e.velocity, e.spread},
                       .colour = {e.colour * e.intensity, e.particleSize},
                       .life = std::bit_cast<glm::uvec4>(lifeSteps(e, ranges[i].count, step)),
                       .range = {ranges[i].first, ranges[i].count, 0u, 0u}});
    }
    return out;
}

ParticleSystem::ParticleSystem(const Device& device, const ParticleScene& scene, const ParticlePlan& plan,
                               const ParticleOptions& options, const std::string& shaderDir, VkPipelineCache cache,
                               const PassTarget& hdrPass, VkSampleCountFlagBits samples)
    : device_(device), submitter_(device), scene_(scene), plan_(plan), options_(options), cache_(cache),
      hdrPass_(hdrPass), samples_(samples), step_(options.step), tick_(options.startTick) {
    const VkDevice vk = device.handle;
    const VkPhysicalDeviceLimits& limits = device.info.limits;
    const bool onCompute = options.queue == UpdateQueue::Compute;
    updateQueue_ = onCompute ? device.compute : device.graphics;
    updateFamily_ = onCompute ? device.computeFamily() : device.families.graphics;
    transfer_ = updateFamily_ != device.families.graphics;

    //> workgroup
    // The workgroup size is a specialization constant, so it must be checked here: the
    // specification bounds it by maxComputeWorkGroupSize[0] and maxComputeWorkGroupInvocations.
    const uint32_t largest = std::min(limits.maxComputeWorkGroupSize[0], limits.maxComputeWorkGroupInvocations);
    if (options.workgroupGiven && (options.workgroup == 0 || options.workgroup > largest))
        throw UsageError("--workgroup " + std::to_string(options.workgroup) + ": " + device.info.name +
                         " allows 1 to " + std::to_string(largest) +
                         " invocations (maxComputeWorkGroupSize[0], maxComputeWorkGroupInvocations)");
    workgroup_ = std::min(options.workgroup, largest);
    // ceil(n / size) groups; beyond maxComputeWorkGroupCount[0] they continue in rows of y.
    const uint64_t groups = (uint64_t(scene.count) + workgroup_ - 1) / workgroup_;
    groupsX_ = uint32_t(std::min<uint64_t>(groups, limits.maxComputeWorkGroupCount[0]));
    groupsY_ = uint32_t((groups + groupsX_ - 1) / groupsX_);
    if (groupsY_ > limits.maxComputeWorkGroupCount[1])
        throw Error(std::to_string(scene.count) + " particles need more workgroups than " + device.info.name +
                    " dispatches at once");
    //< workgroup

    //> allocate
    // The particles live in storage buffers that the update binds as storage and the draw as
    // vertex buffers: three, one per member (SoA), or one of whole particles (AoS). A count the
    // device cannot hold is refused with the memory it asked for.
    const bool soa = scene.layout == ParticleLayout::Soa;
    bytes_ = VkDeviceSize(scene.count) * sizeof(shared::Particle);
    const VkDeviceSize each = soa ? bytes_ / 3 : bytes_;
    const std::string asked =
        scene.countFrom + " " + std::to_string(scene.count) + ": the particles need " + mib(bytes_);
    if (each > limits.maxStorageBufferRange)
        throw Error(asked + (soa ? ", " + mib(each) + " per member array; " : " in one storage buffer; ") +
                    device.info.name + " binds at most " + mib(limits.maxStorageBufferRange) +
                    " (maxStorageBufferRange)");
    VkDeviceSize largestHeap = 0;
    for (const VkMemoryHeap& h : device.info.memoryHeaps)
        if (h.flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) largestHeap = std::max(largestHeap, h.size);
    if (bytes_ > largestHeap)
        throw Error(asked + "; the largest device-local heap of " + device.info.name + " has " + mib(largestHeap));
    try {
        for (int m = 0; m < (soa ? 3 : 1); ++m)
            members_.push_back(createBuffer(device, each,
                                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                                VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT));
    } catch (const Error& e) {
        throw Error(asked + " of device memory, and allocating it failed: " + e.what());
    }
    // All zero; the first update sets each particle's wait for its birth. Filled on the update's
    // queue, so that its family owns the buffers from the start.
    submitter_.submitAndWait(updateFamily_, [&](VkCommandBuffer cmd) {
        for (const Buffer& b : members_) vkCmdFillBuffer(cmd, b.handle, 0, VK_WHOLE_SIZE, 0);
        barrier(cmd, {VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT}, kUpdateAccess);
    });
    //< allocate
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = 0; b < 4; ++b)
        bindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    setLayout_ = createSetLayout(vk, bindings);
    pool_ = createPoolFor(vk, bindings, 1);
    set_ = allocateSets(vk, pool_, setLayout_, 1)[0];
    for (uint32_t m = 0; m < 3; ++m) // AoS: the one buffer behind all three (only binding 0 is read)
        writeBufferDescriptor(vk, set_, m, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, members_[soa ? m : 0].handle);
    uploadEmitters(gpuEmitters(scene, step_));

    updateCode_ = loadSpirv(shaderDir + "/particles.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT);
    updateLayout_ = createPipelineLayout(vk, {setLayout_},
                                         {{VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(sizeof(shared::ParticlePush))}});
    createUpdatePipeline();

    drawLayout_ =
        createPipelineLayout(vk, {}, {{VK_SHADER_STAGE_VERTEX_BIT, 0, uint32_t(sizeof(shared::ParticleDrawPush))}});
    drawCode_ = loadSpirv(shaderDir + "/particle.vert.spv", VK_SHADER_STAGE_VERTEX_BIT);
    drawFragmentCode_ = loadSpirv(shaderDir + "/particle.frag.spv", VK_SHADER_STAGE_FRAGMENT_BIT);
    createDrawPipeline();

    if (options.snapshotEvery > 0) {
        pending_.resize(kFramesInFlight);
        const uint32_t k = std::min(options.snapshotCount, scene.count);
        for (Pending& p : pending_)
            p.host = createBuffer(device, std::max<VkDeviceSize>(k, 1) * sizeof(shared::Particle),
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    }

    if (options.compareBandwidth) {
        // The bytes the update must move: it reads and writes position and velocity (32 bytes),
        // so the copy copies 32 bytes per particle, and the shader 2 uvec4s.
        const VkDeviceSize moved = VkDeviceSize(scene.count) * 32;
        constexpr VkBufferUsageFlags usage =
            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        scratchSource_ = createBuffer(device, moved, usage, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        scratchTarget_ = createBuffer(device, moved, usage, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        submitter_.submitAndWait(updateFamily_, [&](VkCommandBuffer cmd) {
            vkCmdFillBuffer(cmd, scratchSource_.handle, 0, VK_WHOLE_SIZE, 0x3f800000u);
            bufferBarrier(cmd, scratchSource_.handle, {VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                          {VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT});
        });
        const std::vector<VkDescriptorSetLayoutBinding> copyBindings = {
            {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
        copyLayout_ = createSetLayout(vk, copyBindings);
        copyPool_ = createPoolFor(vk, copyBindings, 1);
        copySet_ = allocateSets(vk, copyPool_, copyLayout_, 1)[0];
        writeBufferDescriptor(vk, copySet_, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, scratchTarget_.handle);
        writeBufferDescriptor(vk, copySet_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, scratchSource_.handle);
        copyPipelineLayout_ =
            createPipelineLayout(vk, {copyLayout_}, {{VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(sizeof(uint32_t))}});
        const ShaderModule copyModule =
            createShaderModule(vk, loadSpirv(shaderDir + "/bandwidth.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT));
        Specialization copyConstant;
        copyConstant.set(0, int32_t(1)); // COPY
        copy_ = createComputePipeline(vk, copyModule, copyPipelineLayout_, &copyConstant);
    }

    if (onCompute) {
        // Per frame in flight: a command buffer of the update's family and two semaphores; and
        // timestamps where the family has them (the frame loop's are on the graphics queue).
        computePool_ = CommandPool(vk);
        const VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                               .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                               .queueFamilyIndex = updateFamily_};
        VK_CHECK(vkCreateCommandPool(vk, &poolInfo, nullptr, &computePool_.handle));
        compute_.resize(kFramesInFlight);
        const VkSemaphoreCreateInfo semaphoreInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        const bool timed = options.timed && PassTimer::available(device, updateFamily_);
        for (ComputeSlot& c : compute_) {
            const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                    .commandPool = computePool_,
                                                    .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                    .commandBufferCount = 1};
            VK_CHECK(vkAllocateCommandBuffers(vk, &alloc, &c.cmd));
            c.updated = Semaphore(vk);
            c.drawn = Semaphore(vk);
            VK_CHECK(vkCreateSemaphore(vk, &semaphoreInfo, nullptr, &c.updated.handle));
            VK_CHECK(vkCreateSemaphore(vk, &semaphoreInfo, nullptr, &c.drawn.handle));
            if (timed) c.timer = PassTimer(device, updateFamily_, kComputePasses);
        }
    }
}

// The emitters as the update reads them, in a buffer of the update's family, bound at binding 3:
// made in the constructor, and again when the substeps knob changes the step (changeStep).
void ParticleSystem::uploadEmitters(const std::vector<shared::GpuEmitter>& emitters) {
    emitters_ = uploadBuffer(submitter_, emitters, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                             VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    handOver(emitters_, {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT});
    writeBufferDescriptor(device_.handle, set_, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, emitters_.handle);
}

// The draw reads the particle members as per-instance vertex attributes: one binding with a
// 48-byte stride (AoS), or one binding per member array (SoA, offsets set at bind time). Made in
// the constructor, and again when the substeps knob changes the step that the fade-in counts in.
void ParticleSystem::createDrawPipeline() {
    const uint32_t fadeInSteps = uint32_t(std::max(1.0, std::round(0.05 / double(step_))));
    const SpirvShader vertexVariant =
        checkSpirv(drawCode_.path + " (specialized)", VK_SHADER_STAGE_VERTEX_BIT,
                   specializeSpirv(drawCode_.words, {{0, scene_.billboards}, {1, fadeInSteps}}));
    const ShaderModule vertexModule = createShaderModule(device_.handle, vertexVariant);
    const ShaderModule fragmentModule = createShaderModule(device_.handle, drawFragmentCode_);
    //> draw-pipeline
    GraphicsPipelineDesc desc{.vertex = vertexModule.handle,
                              .fragment = fragmentModule.handle,
                              .vertexCode = &vertexVariant,
                              .fragmentCode = &drawFragmentCode_,
                              .topology = scene_.billboards ? VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST
                                                            : VK_PRIMITIVE_TOPOLOGY_POINT_LIST,
                              .cullMode = VK_CULL_MODE_NONE,
                              .samples = samples_,
                              .colourBlend = kAdditive,              // light adds up in any order: no sorting needed
                              .depthStencil = depthState(kPbrDepth), // chapter 10's reverse-Z
                              .layout = drawLayout_,
                              .renderPass = hdrPass_.renderPass(),
                              .rendering = &hdrPass_.desc()};
    desc.depthStencil->depthWriteEnable = VK_FALSE; // tested against the scene, never hiding each other
    if (scene_.layout == ParticleLayout::Aos) {
        desc.bindings = {{0, sizeof(shared::Particle), VK_VERTEX_INPUT_RATE_INSTANCE}};
        for (uint32_t m = 0; m < 3; ++m) desc.attributes.push_back({m, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16 * m});
    } else {
        for (uint32_t m = 0; m < 3; ++m) {
            desc.bindings.push_back({m, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_INSTANCE});
            desc.attributes.push_back({m, m, VK_FORMAT_R32G32B32A32_SFLOAT, 0});
        }
    }
    draw_ = createGraphicsPipeline(device_.handle, cache_, desc);
    //< draw-pipeline
}

// The update, specialized like chapter 10's fragment shaders: the plan's forces, the scene's
// integrator, the layout and the workgroup size frozen, and the code they make dead removed. Made
// in the constructor, and again when the integrator knob changes the scene's (rebuildUpdate).
void ParticleSystem::createUpdatePipeline() {
    const SpirvShader updateVariant = checkSpirv(updateCode_.path + " (specialized)", VK_SHADER_STAGE_COMPUTE_BIT,
                                                 specializeSpirv(updateCode_.words, {{0, workgroup_},
                                                                                     {1, uint32_t(scene_.integrator)},
                                                                                     {2, plan_.gravity},
                                                                                     {3, plan_.drag},
                                                                                     {4, plan_.attractor},
                                                                                     {5, plan_.ground},
                                                                                     {6, uint32_t(scene_.layout)}}));
    updateInstructions_ = instructionCount(updateVariant.words);
    // The module goes at the end of this function: a pipeline keeps what it needs of it.
    const ShaderModule updateModule = createShaderModule(device_.handle, updateVariant);
    update_ = createComputePipeline(device_.handle, updateModule, updateLayout_);
}

void ParticleSystem::rebuildUpdate() {
    vkDeviceWaitIdle(device_.handle); // no update in flight, on either queue, may still use the old pipeline
    createUpdatePipeline();
}

} // namespace vkt
