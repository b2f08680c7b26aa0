// Chapter 11: particles simulated by a compute shader and drawn by the graphics pipeline from
// the same storage buffer. The update runs before the frame's HDR pass; a buffer barrier makes
// its writes visible to the vertex-input stage, and the next frame's update waits for the draw's
// reads. Or the update runs on the compute queue: its own submission, ordered with the frame's
// by two semaphores, and where that queue is of another family, the buffers' ownership released
// and acquired on each side. Builds on chapters 01-10 (the renderer draws the scene and calls
// back into its pass).
#pragma once

#include "buffers.hpp"
#include "descriptors.hpp"
#include "emitters.hpp"
#include "frames.hpp"
#include "owner.hpp"
#include "pass_target.hpp"
#include "renderer.hpp"
#include "shader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace vkt {

class RenderApp;

// A particle as the host reads it back: the three vec4 members, whatever the GPU layout.
struct ParticleState {
    glm::vec4 positionLife, velocity, colour;
};
struct ParticleSnapshot {
    uint64_t frame = 0, steps = 0; // after this frame's update, this many steps taken in all
    float step = 0.0f;             // the length of this frame's steps
    std::vector<ParticleState> particles;
};

// Where the update runs: in the frame's command buffer on the graphics queue, or in a command
// buffer of its own on Device::compute (a dedicated compute family where the device has one).
enum class UpdateQueue { Graphics, Compute };

struct ParticleOptions {
    UpdateQueue queue = UpdateQueue::Graphics;
    bool timed = false;       // the frame loop times passes: time the compute queue's too
    uint32_t workgroup = 256; // 0: the default, limited by the device
    bool workgroupGiven = false;
    uint64_t startTick = 0;
    float step = 1.0f / 60.0f; // the run's fixed step (s): lives and waits are counted in it
    bool compareBandwidth = false;
    uint32_t snapshotEvery = 0;  // frames; 0: none
    uint32_t snapshotCount = 64; // particles per snapshot
};

// The emitters as the update reads them, each with the particles it owns and its lives in whole
// steps of `step` (lifeSteps: a vkt::Error for a life of more than 2^24 steps).
std::vector<shared::GpuEmitter> gpuEmitters(const ParticleScene& scene, float step);

class ParticleSystem {
  public:
    ParticleSystem(const Device& device, const ParticleScene& scene, const ParticlePlan& plan,
                   const ParticleOptions& options, const std::string& shaderDir, VkPipelineCache cache,
                   const PassTarget& hdrPass, VkSampleCountFlagBits samples);
    ParticleSystem(const ParticleSystem&) = delete;
    ParticleSystem& operator=(const ParticleSystem&) = delete;

    // Before the HDR pass: `steps` steps of the update (the timed pass "particle update") between
    // its two barriers; with --compare-bandwidth the copy and the copying shader after it.
    // On the compute queue, the same commands go into this frame's compute command buffer, which
    // is submitted here; the frame's own command buffer gets the acquire of the buffers.
    void recordUpdate(FrameLoop& loop, const Frame& frame, const StepPlan& steps);
    // After the HDR pass (before FrameLoop::end): on the compute queue of another family, the
    // release of the buffers back to it. Returns the semaphores the frame's submission waits for
    // (the update) and signals (for the next update).
    FrameSemaphores endFrame(const Frame& frame);
    // Inside the HDR pass, after the scene: the particles, depth-tested, added to the HDR image.
    void recordDraw(const PbrRenderer::PassContext& pass) const;
    // Snapshots and compute-queue timings whose frames have finished (call after FrameLoop::begin
    // has waited for the slot, and once more after the loop, before the timings are written).
    void collect(FrameLoop& loop, uint32_t slot);
    void collectAll(FrameLoop& loop);
    // Which queue and family the update runs on, and what orders it with the draw.
    std::string queueReport() const;
    // After the loop (the GPU is idle): the first `count` particles now, and every snapshot in
    // frame order.
    std::vector<ParticleState> readBack(uint32_t count);
    std::vector<ParticleSnapshot> takeSnapshots(FrameLoop& loop);

    // After the scene's integrator changed (chapter 11's knob, knobs.cpp): waits for the device
    // and rebuilds the update's pipeline for it; nothing else depends on the integrator.
    void rebuildUpdate();
    // After the scene's substeps changed the run's step length to `step` (the substeps knob,
    // knobs.cpp): waits for the device and counts what was counted in steps again in the new
    // ones: every particle's wait and life (each the nearest whole number of new steps, a live
    // particle keeping one at least), the emitters' lives (uploaded again) and the draw's fade-in
    // (its pipeline rebuilt). `emitters`: gpuEmitters(scene, step), which the caller makes first,
    // so that a life of more than 2^24 new steps is refused before anything changes.
    void changeStep(float step, const std::vector<shared::GpuEmitter>& emitters);

    uint64_t steps() const { return tick_; }
    float step() const { return step_; }
    bool stepChanged() const { return stepChanged_; } // the run has had steps of more than one length
    uint32_t workgroup() const { return workgroup_; }
    size_t updateInstructions() const { return updateInstructions_; }
    VkDeviceSize bytes() const { return bytes_; }

  private:
    void createUpdatePipeline();
    void createDrawPipeline();
    void uploadEmitters(const std::vector<shared::GpuEmitter>& emitters);
    void rescaleSteps(double ratio); // changeStep: the waits and lives of the particles
    void barrier(VkCommandBuffer cmd, const BufferAccess& from, const BufferAccess& to,
                 uint32_t fromFamily = VK_QUEUE_FAMILY_IGNORED, uint32_t toFamily = VK_QUEUE_FAMILY_IGNORED) const;
    void recordUpdateCommands(VkCommandBuffer cmd, PassTimer& timer, const Frame& frame, const StepPlan& steps);
    void acquireFromGraphics(VkCommandBuffer cmd, const BufferAccess& use);
    void submitUpdate(const Frame& frame);
    void handOver(const Buffer& buffer, const BufferAccess& use) const;
    void recordCopyOut(VkCommandBuffer cmd, uint32_t count, VkBuffer dst) const;
    std::vector<ParticleState> unpack(const Buffer& host, uint32_t count) const;
    void recordBandwidthPasses(VkCommandBuffer cmd, PassTimer& timer);

    const Device& device_;
    mutable Submitter submitter_; // uploads, ownership hand-overs and read-backs outside the frames
    const ParticleScene& scene_;  // its integrator may change between frames (rebuildUpdate)
    const ParticlePlan plan_;
    const ParticleOptions options_;
    const VkPipelineCache cache_;
    const PassTarget& hdrPass_; // what the draw is made for
    const VkSampleCountFlagBits samples_;
    float step_; // the run's step length (s): lives and waits are counted in it (changeStep)
    bool stepChanged_ = false;
    // The update's queue and family; `transfer_`: another family than the graphics one, so the
    // buffers change owner twice a frame.
    VkQueue updateQueue_ = VK_NULL_HANDLE;
    uint32_t updateFamily_ = 0;
    bool transfer_ = false;
    VkDeviceSize bytes_ = 0;
    uint32_t workgroup_ = 256;
    uint64_t tick_ = 0;      // steps taken, from --start-tick
    double simulated_ = 0.0; // seconds simulated
    uint32_t groupsX_ = 1, groupsY_ = 1;
    size_t updateInstructions_ = 0;
    std::vector<Buffer> members_; // SoA: positions and life, velocities, colours; AoS: one buffer of particles
    Buffer emitters_;
    DescriptorSetLayout setLayout_;
    DescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    SpirvShader updateCode_;
    PipelineLayout updateLayout_;
    Pipeline update_;
    SpirvShader drawCode_, drawFragmentCode_;
    PipelineLayout drawLayout_;
    Pipeline draw_;
    // --dump-every: per frame in flight, a host buffer and which frame it holds.
    struct Pending {
        Buffer host;
        std::optional<ParticleSnapshot> snapshot;
    };
    std::vector<Pending> pending_;
    std::vector<ParticleSnapshot> snapshots_;
    // UpdateQueue::Compute, per frame in flight: the command buffer, the semaphore the frame's
    // draw waits for, the one the next update waits for, and the update's own timestamps.
    struct ComputeSlot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        Semaphore updated, drawn;
        PassTimer timer;
    };
    CommandPool computePool_;
    std::vector<ComputeSlot> compute_;
    std::optional<uint32_t> drawnSlot_; // the slot whose `drawn` the next update waits for
    bool releasedToCompute_ = false;    // the last frame gave the buffers back to the compute family
    // --compare-bandwidth: the same bytes as the update moves, copied by vkCmdCopyBuffer and by a
    // trivial copying shader (shaders/bandwidth.comp).
    Buffer scratchSource_, scratchTarget_;
    DescriptorSetLayout copyLayout_;
    DescriptorPool copyPool_;
    VkDescriptorSet copySet_ = VK_NULL_HANDLE;
    PipelineLayout copyPipelineLayout_;
    Pipeline copy_;
};

// Chapter 11's knobs, in a window (knobs.cpp: support): I takes the next integrator and rebuilds
// the update's pipeline; S takes the next of 1, 2, 4 and 8 substeps, which gives the run another
// step length: `clock` is made again for frames of `nominal` seconds, and the system counts its
// lives in the new steps (changeStep). Whether one turned; what it rebuilt is printed.
bool turnParticleKnobs(RenderApp& app, ParticleScene& particles, ParticleSystem& system, StepClock& clock,
                       double nominal);
// The knobs' settings, with what the committed accuracy data measured for the two together.
std::string particleKnobReport(const ParticleScene& particles);

} // namespace vkt
