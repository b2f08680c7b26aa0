#include "frames.hpp"

#include "app.hpp"
#include "check.hpp"

#include <algorithm>
#include <cstdio>

namespace vkt {

FrameLoop::FrameLoop(const FrameLoopConfig& config)
    : device_(*config.device), window_(config.window), config_(config),
      harness_(device_, config.harness, kFramesInFlight) {
    const VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                           .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                           .queueFamilyIndex = device_.families.graphics};
    pool_ = CommandPool(device_.handle);
    VK_CHECK(vkCreateCommandPool(device_.handle, &poolInfo, nullptr, &pool_.handle));

    //> frames-in-flight
    // Per frame in flight: a command buffer, a fence the CPU waits on before reusing them, and the
    // semaphore the acquire signals. The render-finished semaphores belong to the images instead.
    slots_.resize(kFramesInFlight);
    for (Slot& s : slots_) {
        const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                .commandPool = pool_,
                                                .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                .commandBufferCount = 1};
        VK_CHECK(vkAllocateCommandBuffers(device_.handle, &alloc, &s.cmd));
        const VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO,
                                          .flags = VK_FENCE_CREATE_SIGNALED_BIT}; // the first wait returns at once
        s.inFlight = Fence(device_.handle);
        VK_CHECK(vkCreateFence(device_.handle, &fenceInfo, nullptr, &s.inFlight.handle));
        const VkSemaphoreCreateInfo semInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        s.imageAvailable = Semaphore(device_.handle);
        VK_CHECK(vkCreateSemaphore(device_.handle, &semInfo, nullptr, &s.imageAvailable.handle));
    }
    //< frames-in-flight
    createTarget();
}

FrameLoop::~FrameLoop() {
    vkDeviceWaitIdle(device_.handle);
    destroyTarget();
    // The fences and semaphores; the members then go: the harness (its timers, buffers and
    // offscreen images), the pool.
    slots_.clear();
}

ImageState FrameLoop::finalState() const {
    if (headless())
        return {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
    // Presentation is ordered by the render-finished semaphore and needs no access of ours. The
    // stage is ALL_COMMANDS, not NONE, so that end()'s optional read-back barrier chains to it.
    return {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE};
}

void FrameLoop::createTarget() {
    if (headless()) { // the harness's images, one per frame in flight; nothing is presented
        target_ = harness_.offscreenImages({config_.size.width, config_.size.height}, config_.headlessFormat,
                                           config_.extraUsage, kFramesInFlight);
        return;
    }
    //> recreate-swapchain
    // The old swapchain is handed over, and destroyed (its views first) only after the new one
    // exists, when the assignment replaces it; the GPU is idle.
    swapchain_ = createSwapchain({.physical = device_.physical,
                                  .device = device_.handle,
                                  .surface = window_->surface,
                                  .framebuffer = window_->glfw.framebufferSize(),
                                  .presentMode = config_.presentMode,
                                  .graphicsFamily = device_.families.graphics,
                                  .presentFamily = *device_.families.present,
                                  .oldSwapchain = swapchain_.handle,
                                  .readback = config_.harness.readback,
                                  .extraUsage = config_.extraUsage});
    //< recreate-swapchain
    if (config_.harness.readback && !readableFormat(swapchain_.format))
        throw Error("--output needs an 8-bit RGBA or BGRA swapchain format, and this surface offers format " +
                    std::to_string(int(swapchain_.format)));
    target_ = {.format = swapchain_.format, .extent = swapchain_.extent, .images = swapchain_.images};
    for (const ImageView& view : swapchain_.views) target_.views.push_back(view);
    const VkSemaphoreCreateInfo semInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (uint32_t i = 0; i < imageCount(); ++i) {
        renderDone_.emplace_back(device_.handle);
        VK_CHECK(vkCreateSemaphore(device_.handle, &semInfo, nullptr, &renderDone_.back().handle));
    }
}

void FrameLoop::destroyTarget() {
    renderDone_.clear();
}

void FrameLoop::recreate() {
    while (window_->glfw.minimized() && !window_->glfw.shouldClose() && !stopRequested())
        window_->glfw.waitEvents(); // nothing to draw into
    if (window_->glfw.shouldClose()) return;
    noteLoopEvent(LoopEvent::Recreation); // for a stop signal's report (app.hpp)
    // Idle: no frame still uses the old images or their semaphores.
    VK_CHECK(vkDeviceWaitIdle(device_.handle));
    destroyTarget();
    createTarget();
    ++recreations_;
    needRecreate_ = false;
    std::printf("swapchain recreated: %ux%u\n", swapchain_.extent.width, swapchain_.extent.height);
}

std::optional<Frame> FrameLoop::finish() {
    waitIdle(); // so that the caller may destroy what the frames used
    finished_ = true;
    if (frameCounter_ == 0) throwIfStopRequested(); // a signal before any frame: nothing to write
    return std::nullopt;
}

std::optional<Frame> FrameLoop::begin() {
    if (finished_) return std::nullopt;
    // --frames reached, or a signal: no new frame begins. The frames already submitted finish, and
    // the last of them, read back like every frame when an output is asked for, is the output.
    if (window_) {
        window_->glfw.pollEvents(); // the size and iconify callbacks run here: no window-system round trip
        if (window_->glfw.takeResized() || window_->glfw.minimized()) needRecreate_ = true;
        if (needRecreate_ && !harness_.runOver(frameCounter_)) recreate();
    }
    if (harness_.runOver(frameCounter_) || (window_ && window_->glfw.shouldClose())) return finish();
    //> wait-slot
    const uint32_t slotIndex = static_cast<uint32_t>(frameCounter_ % kFramesInFlight);
    Slot& slot = slots_[slotIndex];
    VK_CHECK(vkWaitForFences(device_.handle, 1, &slot.inFlight.handle, VK_TRUE, UINT64_MAX));
    //< wait-slot
    if (harness_.runOver(frameCounter_)) return finish(); // the wait can be as long as a frame: a signal during it
    harness_.slotFree(slotIndex, frameCounter_);          // --timings: the slot's timestamps, the CPU's frame time

    Frame f{.number = frameCounter_, .seconds = harness_.animationSeconds(frameCounter_), .slot = slotIndex};
    //> acquire
    if (headless()) {
        f.imageIndex = f.slot; // the slot's fence also guards its offscreen image
    } else {
        for (;;) {
            const VkResult r = vkAcquireNextImageKHR(device_.handle, swapchain_.handle, UINT64_MAX, slot.imageAvailable,
                                                     VK_NULL_HANDLE, &f.imageIndex);
            if (r == VK_ERROR_OUT_OF_DATE_KHR) {      // cannot render into this swapchain at all
                if (stopRequested()) return finish(); // a signal during the acquire: no recreation
                recreate();
                if (window_->glfw.shouldClose() || stopRequested()) return finish();
                continue;
            }
            if (r == VK_ERROR_SURFACE_LOST_KHR && window_->glfw.shouldClose()) return finish(); // its display is gone
            if (r == VK_SUBOPTIMAL_KHR)
                needRecreate_ = true; // still usable: render, present, then recreate
            else
                VK_CHECK(r);
            break;
        }
    }
    // Reset only now: had the acquire thrown, a reset fence would never be signalled again.
    VK_CHECK(vkResetFences(device_.handle, 1, &slot.inFlight.handle));
    VK_CHECK(vkResetCommandBuffer(slot.cmd, 0));
    const VkCommandBufferBeginInfo beginInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                             .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vkBeginCommandBuffer(slot.cmd, &beginInfo));
    //< acquire
    harness_.commandsBegun(f.slot, slot.cmd, f.number);

    // A window's close or a signal can make any frame the last: each is read back.
    f.readBack = config_.harness.readback;
    f.cmd = slot.cmd;
    f.image = target_.images[f.imageIndex];
    f.view = view(f.imageIndex);
    f.extent = extent();
    return f;
}

void FrameLoop::end(const Frame& frame, const ImageState& last, const FrameSemaphores& semaphores) {
    Slot& slot = slots_[frame.slot];
    if (last.layout != finalLayout())
        throw Error("a frame's image must end in the target's final layout before FrameLoop::end");
    if (frame.readBack) harness_.readBack(frame.slot, frame.cmd, frame.image, frame.extent, last); // --output
    VK_CHECK(vkEndCommandBuffer(frame.cmd));

    //> submit
    const VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                            .commandBuffer = frame.cmd};
    // Waits: the acquired image (windowed), then the chapter's; signals: the present's semaphore
    // (windowed), then the chapter's.
    FrameSemaphores all;
    if (!headless()) {
        all.wait.push_back({.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                            .semaphore = slot.imageAvailable,
                            .stageMask = kAcquireWaitStages});
        all.signal.push_back({.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                              .semaphore = renderDone_[frame.imageIndex],
                              .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT});
    }
    all.wait.insert(all.wait.end(), semaphores.wait.begin(), semaphores.wait.end());
    all.signal.insert(all.signal.end(), semaphores.signal.begin(), semaphores.signal.end());
    const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                               .waitSemaphoreInfoCount = uint32_t(all.wait.size()),
                               .pWaitSemaphoreInfos = all.wait.data(),
                               .commandBufferInfoCount = 1,
                               .pCommandBufferInfos = &cmdInfo,
                               .signalSemaphoreInfoCount = uint32_t(all.signal.size()),
                               .pSignalSemaphoreInfos = all.signal.data()};
    VK_CHECK(vkQueueSubmit2(device_.graphics, 1, &submit, slot.inFlight));
    //< submit
    ++frameCounter_;
    if (headless()) return;

    //> present
    // The present waits on the semaphore of *this image*. A per-frame semaphore could still be
    // pending in an earlier present of another image when the next frame signals it again.
    const VkPresentInfoKHR present{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                                   .waitSemaphoreCount = 1,
                                   .pWaitSemaphores = &renderDone_[frame.imageIndex].handle,
                                   .swapchainCount = 1,
                                   .pSwapchains = &swapchain_.handle,
                                   .pImageIndices = &frame.imageIndex};
    const VkResult r = vkQueuePresentKHR(device_.present, &present);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
        needRecreate_ = true;
    else if (r != VK_ERROR_SURFACE_LOST_KHR || !window_->glfw.shouldClose()) // lost with its display: begin() ends
        VK_CHECK(r);
    //< present
}

void FrameLoop::waitIdle() const {
    VK_CHECK(vkDeviceWaitIdle(device_.handle));
}

//> finish
void FrameLoop::writeOutputs(const Options& options, std::vector<OutputFile> more) {
    waitIdle(); // the harness reads what the frames wrote once the GPU is idle
    harness_.writeOutputs(options, format(), headless() ? "headless" : "windowed", extent(), frameCounter_,
                          std::move(more));
    std::printf("frames rendered: %llu\n", static_cast<unsigned long long>(frameCounter_));
    if (!headless()) std::printf("swapchain recreations: %u\n", recreations_);
}
//< finish

} // namespace vkt
