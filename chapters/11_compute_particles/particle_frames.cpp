// Chapter 11: what the particle system records and reads each frame: the update (on the frame's
// queue or its own), its semaphores and ownership transfers, the draw, and the read-backs.
#include "particles.hpp"

#include "barriers.hpp"
#include "check.hpp"
#include "particle_access.hpp"
#include "shared.h"

#include <algorithm>
#include <cstring>

namespace vkt {

// A buffer that uploadBuffer left to the graphics family, given to the update's family: a
// release on the graphics queue, then the matching acquire on the update's queue.
void ParticleSystem::handOver(const Buffer& buffer, const BufferAccess& use) const {
    if (!transfer_) return;
    const uint32_t from = device_.families.graphics, to = updateFamily_;
    submitter_.submitAndWait(from, [&](VkCommandBuffer cmd) { bufferBarrier(cmd, buffer.handle, {}, {}, from, to); });
    submitter_.submitAndWait(to, [&](VkCommandBuffer cmd) { bufferBarrier(cmd, buffer.handle, {}, use, from, to); });
}

std::string ParticleSystem::queueReport() const {
    const uint32_t g = device_.families.graphics;
    if (compute_.empty())
        return "particle update: on the graphics queue (family " + std::to_string(g) +
               "), in the frame's command buffer; buffer barriers order it with the draw\n";
    if (!transfer_)
        return "particle update: on the compute queue, of the graphics family " + std::to_string(g) +
               " (no dedicated compute family): its own submission, ordered with the draw by two semaphores\n";
    return "particle update: on the dedicated compute family " + std::to_string(updateFamily_) +
           ": its own submission, ordered with the draw (family " + std::to_string(g) +
           ") by two semaphores, with the buffers' ownership released and acquired on each side\n";
}

void ParticleSystem::recordUpdate(FrameLoop& loop, const Frame& frame, const StepPlan& steps) {
    if (compute_.empty()) {
        recordUpdateCommands(frame.cmd, loop.harness().timer(frame.slot), frame,
                             steps); // into the frame: one queue, barriers only
        return;
    }
    //> update-on-compute
    ComputeSlot& c = compute_[frame.slot];
    VK_CHECK(vkResetCommandBuffer(c.cmd, 0)); // its last submission finished: FrameLoop::begin waited for the slot
    const VkCommandBufferBeginInfo beginInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                             .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vkBeginCommandBuffer(c.cmd, &beginInfo));
    c.timer.reset(c.cmd, frame.number);
    recordUpdateCommands(c.cmd, c.timer, frame, steps);
    VK_CHECK(vkEndCommandBuffer(c.cmd));
    submitUpdate(frame);
    // The draw's half of the ownership transfer: the acquire, matching the release that ends the
    // update's command buffer, before the render pass begins. It follows the release because the
    // frame's submission waits for the update's semaphore at ALL_COMMANDS (endFrame).
    if (transfer_) barrier(frame.cmd, kAcquireSource, kDrawAccess, updateFamily_, device_.families.graphics);
    //< update-on-compute
}

void ParticleSystem::recordUpdateCommands(VkCommandBuffer cmd, PassTimer& timer, const Frame& frame,
                                          const StepPlan& steps) {
    const bool onCompute = !compute_.empty();
    acquireFromGraphics(cmd,
                        {kUpdateAccess.stage | kCopyReadAccess.stage, kUpdateAccess.access | kCopyReadAccess.access});
    if (steps.steps > 0) {
        const Forces& f = scene_.forces;
        const shared::ParticlePush push{
            .dt = steps.step,
            .time = float(simulated_),
            .gravity = f.gravity.value_or(glm::vec3(0.0f)),
            .drag = f.drag.value_or(0.0f),
            .attractor = f.attractor ? f.attractor->position : glm::vec3(0.0f),
            .strength = f.attractor ? f.attractor->strength : 0.0f,
            .softening2 = f.attractor ? f.attractor->softening * f.attractor->softening : 0.0f,
            .groundHeight = f.ground ? f.ground->height : 0.0f,
            .restitution = f.ground ? f.ground->restitution : 0.0f,
            .substeps = steps.steps,
            .count = scene_.count,
            .tick = uint32_t(tick_), // the hash's clock wraps at 2^32 steps, which is harmless
            .emitters = uint32_t(scene_.emitters.size()),
            .flags = tick_ == options_.startTick ? kParticleFirstUpdate : 0u};
        // The barriers are inside the timed pass. lavapipe writes a timestamp's value at its next
        // flush, which a barrier causes, and runs a dispatch when it meets it: a barrier on each
        // side of the dispatch keeps the dispatch between the pass's two timestamps.
        //> update-barriers
        timer.begin(cmd, "particle update");
        // Write-after-read: the previous frame's draw (and copies) read the buffer, and this
        // update overwrites it. Barriers order work across submissions on one queue, too. On the
        // compute queue the semaphore orders it after the draw, and this after the copies of
        // --dump-particles in the previous update's submission.
        barrier(cmd, onCompute ? kCopyReadAccess : kReadersAccess, kUpdateAccess);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, update_);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, updateLayout_, 0, 1, &set_, 0, nullptr);
        vkCmdPushConstants(cmd, updateLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
        vkCmdDispatch(cmd, groupsX_, groupsY_, 1);
        // Read-after-write: the draw's vertex input (and a snapshot's copy) see the new state. On
        // the compute queue only the copies are in this submission; the draw gets the update's
        // writes through the semaphore (and the ownership transfer).
        barrier(cmd, kUpdateAccess, onCompute ? kCopyReadAccess : kReadersAccess);
        timer.end(cmd);
        //< update-barriers
        tick_ += steps.steps;
        simulated_ += double(steps.steps) * double(steps.step);
    }
    if (options_.snapshotEvery > 0 && frame.number % options_.snapshotEvery == 0) {
        Pending& p = pending_[frame.slot];
        const uint32_t k = std::min(options_.snapshotCount, scene_.count);
        recordCopyOut(cmd, k, p.host.handle);
        copyToHostBarrier(cmd);
        p.snapshot = ParticleSnapshot{frame.number, tick_ - options_.startTick, steps.step, {}};
    }
    if (options_.compareBandwidth) recordBandwidthPasses(cmd, timer);
    // The release to the graphics family: everything this submission did to the buffers is
    // finished; the destination scope is the acquire's, on the other queue.
    if (onCompute && transfer_)
        barrier(cmd, {kUpdateAccess.stage | kCopyReadAccess.stage, kUpdateAccess.access | kCopyReadAccess.access},
                kReleaseDestination, updateFamily_, device_.families.graphics);
}

// The update's half of the transfer back, where the last frame's draw released the buffers to
// the update's family: the matching acquire, for `use`. It follows the release because the
// update's submission waits for that frame's semaphore at ALL_COMMANDS (submitUpdate).
void ParticleSystem::acquireFromGraphics(VkCommandBuffer cmd, const BufferAccess& use) {
    if (!releasedToCompute_) return;
    barrier(cmd, kAcquireSource, use, device_.families.graphics, updateFamily_);
    releasedToCompute_ = false;
}

//> compute-queue
// The update's submission: it waits for the previous frame's draw to have read the buffers
// (write-after-read across queues) and signals the semaphore this frame's draw waits for. Both
// signals are at ALL_COMMANDS, so that they follow every command, a release included; each wait
// is at ALL_COMMANDS where an acquire follows it (semaphoreWaitStage).
void ParticleSystem::submitUpdate(const Frame& frame) {
    ComputeSlot& c = compute_[frame.slot];
    const VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                            .commandBuffer = c.cmd};
    const VkSemaphoreSubmitInfo wait{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                     .semaphore = drawnSlot_ ? compute_[*drawnSlot_].drawn.handle : VK_NULL_HANDLE,
                                     .stageMask =
                                         semaphoreWaitStage(transfer_, kUpdateAccess.stage | kCopyReadAccess.stage)};
    const VkSemaphoreSubmitInfo signal{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                       .semaphore = c.updated,
                                       .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
    const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                               .waitSemaphoreInfoCount = drawnSlot_ ? 1u : 0u,
                               .pWaitSemaphoreInfos = &wait,
                               .commandBufferInfoCount = 1,
                               .pCommandBufferInfos = &cmdInfo,
                               .signalSemaphoreInfoCount = 1,
                               .pSignalSemaphoreInfos = &signal};
    VK_CHECK(vkQueueSubmit2(updateQueue_, 1, &submit, VK_NULL_HANDLE));
    drawnSlot_.reset();
}

FrameSemaphores ParticleSystem::endFrame(const Frame& frame) {
    if (compute_.empty()) return {};
    ComputeSlot& c = compute_[frame.slot];
    // The draw's release back to the compute family: its reads are finished before the acquire.
    if (transfer_) {
        barrier(frame.cmd, {kDrawAccess.stage, VK_ACCESS_2_NONE}, kReleaseDestination, device_.families.graphics,
                updateFamily_);
        releasedToCompute_ = true;
    }
    drawnSlot_ = frame.slot;
    return {.wait = {{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                      .semaphore = c.updated,
                      .stageMask = semaphoreWaitStage(transfer_, kDrawAccess.stage)}},
            .signal = {{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                        .semaphore = c.drawn,
                        .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT}}};
}
//< compute-queue

// Each pass is [timestamp, full barrier, the work, full barrier, timestamp], so that the passes
// never overlap and each timestamp is taken with nothing of another pass pending (see
// recordUpdate for why lavapipe needs the barriers on both sides).
void ParticleSystem::recordBandwidthPasses(VkCommandBuffer cmd, PassTimer& timer) {
    const VkDeviceSize moved = scratchTarget_.size;
    timer.begin(cmd, "buffer copy");
    fullBarrier(cmd);
    const VkBufferCopy region{0, 0, moved};
    vkCmdCopyBuffer(cmd, scratchSource_.handle, scratchTarget_.handle, 1, &region);
    fullBarrier(cmd);
    timer.end(cmd);
    timer.begin(cmd, "compute copy");
    fullBarrier(cmd);
    const uint32_t count = uint32_t(moved / 16); // uvec4s
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, copy_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, copyPipelineLayout_, 0, 1, &copySet_, 0, nullptr);
    vkCmdPushConstants(cmd, copyPipelineLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof count, &count);
    vkCmdDispatch(cmd, std::min<uint32_t>((count + 255) / 256, 65535), 1, 1);
    fullBarrier(cmd);
    timer.end(cmd);
}

//> record-draw
void ParticleSystem::recordDraw(const PbrRenderer::PassContext& pass) const {
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_);
    const shared::ParticleDrawPush push{pass.camera.view, pass.camera.projection};
    vkCmdPushConstants(pass.cmd, drawLayout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, &push);
    VkBuffer buffers[3] = {};
    const VkDeviceSize offsets[3] = {0, 0, 0};
    for (size_t m = 0; m < members_.size(); ++m) buffers[m] = members_[m].handle;
    vkCmdBindVertexBuffers(pass.cmd, 0, uint32_t(members_.size()), buffers, offsets);
    vkCmdDraw(pass.cmd, scene_.billboards ? 6 : 1, scene_.count, 0, 0);
}
//< record-draw

// Both sides of the update's barriers, on every buffer of the particles.
void ParticleSystem::barrier(VkCommandBuffer cmd, const BufferAccess& from, const BufferAccess& to, uint32_t fromFamily,
                             uint32_t toFamily) const {
    for (const Buffer& b : members_) bufferBarrier(cmd, b.handle, from, to, fromFamily, toFamily);
}

// The first `count` particles into `dst`, in the GPU's layout (SoA: three runs of `count`).
void ParticleSystem::recordCopyOut(VkCommandBuffer cmd, uint32_t count, VkBuffer dst) const {
    if (count == 0) return;
    if (scene_.layout == ParticleLayout::Aos) {
        const VkBufferCopy region{0, 0, VkDeviceSize(count) * sizeof(shared::Particle)};
        vkCmdCopyBuffer(cmd, members_[0].handle, dst, 1, &region);
        return;
    }
    for (VkDeviceSize m = 0; m < 3; ++m) {
        const VkBufferCopy region{0, m * count * 16, VkDeviceSize(count) * 16};
        vkCmdCopyBuffer(cmd, members_[m].handle, dst, 1, &region);
    }
}

std::vector<ParticleState> ParticleSystem::unpack(const Buffer& host, uint32_t count) const {
    host.invalidate();
    const auto* v = static_cast<const glm::vec4*>(host.mapped);
    std::vector<ParticleState> out(count);
    for (uint32_t i = 0; i < count; ++i)
        out[i] = scene_.layout == ParticleLayout::Aos ? ParticleState{v[3 * i], v[3 * i + 1], v[3 * i + 2]}
                                                      : ParticleState{v[i], v[count + i], v[2 * count + i]};
    return out;
}

void ParticleSystem::collect(FrameLoop& loop, uint32_t slot) {
    // The compute queue's timings: the slot's frame finished, and with it the update it waited for.
    if (!compute_.empty())
        compute_[slot].timer.collect(
            [&](uint64_t frame, const char* name, double ms) { loop.harness().addPassTime(frame, name, ms); });
    if (pending_.empty() || !pending_[slot].snapshot) return;
    Pending& p = pending_[slot];
    p.snapshot->particles = unpack(p.host, std::min(options_.snapshotCount, scene_.count));
    snapshots_.push_back(std::move(*p.snapshot));
    p.snapshot.reset();
}

void ParticleSystem::collectAll(FrameLoop& loop) {
    for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) collect(loop, slot); // the GPU is idle
}

std::vector<ParticleSnapshot> ParticleSystem::takeSnapshots(FrameLoop& loop) {
    collectAll(loop);
    std::sort(snapshots_.begin(), snapshots_.end(), // the last frames in flight finish in any order
              [](const ParticleSnapshot& a, const ParticleSnapshot& b) { return a.frame < b.frame; });
    return std::move(snapshots_);
}

std::vector<ParticleState> ParticleSystem::readBack(uint32_t count) {
    count = std::min(count, scene_.count);
    if (count == 0) return {};
    Buffer host = createBuffer(device_, VkDeviceSize(count) * sizeof(shared::Particle),
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    submitter_.submitAndWait(updateFamily_, [&](VkCommandBuffer cmd) {
        acquireFromGraphics(cmd, kCopyReadAccess); // what the last frame's draw gave back
        barrier(cmd, {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT}, kCopyReadAccess);
        recordCopyOut(cmd, count, host.handle);
        copyToHostBarrier(cmd);
    });
    return unpack(host, count);
}

} // namespace vkt
