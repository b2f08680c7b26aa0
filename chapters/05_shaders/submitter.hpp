// Chapter 05: work submitted outside the frame loop (a compute dispatch, uploads, read-backs),
// recorded, submitted and waited for.
#pragma once

#include "barriers.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace vkt {

class Device;

//> submitter
// One command pool, one command buffer and one fence per queue family, created on a family's
// first submission and reused by every later one: an upload allocates nothing of its own.
class Submitter {
  public:
    explicit Submitter(const Device& owner) : device(owner) {}
    // Records with `record`, submits to the graphics queue (or the queue of `family`) and waits.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record);
    void submitAndWait(uint32_t family, const std::function<void(VkCommandBuffer)>& record);

    const Device& device;

  private:
    struct PerQueue {
        uint32_t family = 0;
        VkQueue queue = VK_NULL_HANDLE;
        CommandPool pool;
        VkCommandBuffer cmd = VK_NULL_HANDLE; // freed with its pool
        Fence done;
    };
    std::vector<PerQueue> queues_;
};
//< submitter

} // namespace vkt
