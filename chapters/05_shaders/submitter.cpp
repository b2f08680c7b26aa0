#include "submitter.hpp"

#include "check.hpp"
#include "device.hpp"

namespace vkt {

void Submitter::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
    submitAndWait(device.families.graphics, record);
}

void Submitter::submitAndWait(uint32_t family, const std::function<void(VkCommandBuffer)>& record) {
    PerQueue* q = nullptr;
    for (PerQueue& p : queues_)
        if (p.family == family) q = &p;
    if (!q) { // the family's first submission
        PerQueue& p = queues_.emplace_back();
        p.family = family;
        p.queue = family == device.families.graphics ? device.graphics
                  : family == device.computeFamily() ? device.compute
                                                     : device.transfer;
        const VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                               .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                               .queueFamilyIndex = family};
        p.pool = CommandPool(device.handle);
        VK_CHECK(vkCreateCommandPool(device.handle, &poolInfo, nullptr, &p.pool.handle));
        const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                .commandPool = p.pool,
                                                .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                .commandBufferCount = 1};
        VK_CHECK(vkAllocateCommandBuffers(device.handle, &alloc, &p.cmd));
        const VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        p.done = Fence(device.handle);
        VK_CHECK(vkCreateFence(device.handle, &fenceInfo, nullptr, &p.done.handle));
        q = &p;
    }
    //> submit-and-wait
    // The last submission was waited for, so the pool may be reset: that returns the command
    // buffer to the initial state, even if an exception left it half recorded.
    VK_CHECK(vkResetCommandPool(device.handle, q->pool, 0));
    const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                         .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vkBeginCommandBuffer(q->cmd, &begin));
    record(q->cmd);
    VK_CHECK(vkEndCommandBuffer(q->cmd));
    const VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                            .commandBuffer = q->cmd};
    const VkSubmitInfo2 submit{
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .commandBufferInfoCount = 1, .pCommandBufferInfos = &cmdInfo};
    VK_CHECK(vkQueueSubmit2(q->queue, 1, &submit, q->done));
    VK_CHECK(vkWaitForFences(device.handle, 1, &q->done.handle, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(device.handle, 1, &q->done.handle));
    //< submit-and-wait
}

} // namespace vkt
