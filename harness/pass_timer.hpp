// GPU timestamps around named passes, the measurement behind --timings.
//
// harness: safe to skip on a first read. The frame loop keeps one per frame in flight through
// frame_harness.hpp; chapters 10 and 11 time work of their own with one.
#pragma once

#include "owner.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace vkt {

class Device;

using QueryPool = DeviceObject<VkQueryPool, vkDestroyQueryPool>;

// How the timestamps of a queue family become times: only their low timestampValidBits count, a
// difference wraps within them, and timestampPeriod is nanoseconds per tick.
struct TimestampScale {
    TimestampScale() = default;
    TimestampScale(const Device& device, uint32_t family);
    double ms(uint64_t begin, uint64_t end) const { return double(((end & mask) - (begin & mask)) & mask) * msPerTick; }

    uint64_t mask = 0;
    double msPerTick = 0;
};

// GPU timestamps around named passes in one command buffer, read back once it has finished. The
// frame loop keeps one per frame in flight; work submitted to another queue keeps its own, made
// for that queue's family. Empty (records nothing) unless created.
class PassTimer {
  public:
    PassTimer() = default;
    PassTimer(const Device& device, uint32_t family, uint32_t maxPasses);
    // Whether queues of `family` write timestamps that can be read as times: valid bits, and a
    // period to turn ticks into nanoseconds.
    static bool available(const Device& device, uint32_t family);
    // At the start of the command buffer, for the frame it belongs to.
    void reset(VkCommandBuffer cmd, uint64_t frameNumber);
    // A pass's two timestamps (`name` must outlive the timer, a literal say); passes beyond
    // maxPasses are not timed.
    void begin(VkCommandBuffer cmd, const char* name);
    void end(VkCommandBuffer cmd);
    // Once the command buffer's work has finished: each pass's frame, name and duration in
    // milliseconds, once. Never blocks.
    void collect(const std::function<void(uint64_t frame, const char* name, double ms)>& each);

  private:
    QueryPool pool_;
    uint32_t maxPasses_ = 0;
    TimestampScale scale_;
    std::vector<const char*> passes_; // names of the passes timed in the last command buffer
    std::vector<uint64_t> ticks_;     // their timestamps
    uint64_t frameNumber_ = 0;
    bool pending_ = false;
};

} // namespace vkt
