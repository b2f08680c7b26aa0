// harness: safe to skip on a first read. GPU timestamps around named passes (pass_timer.hpp).
#include "pass_timer.hpp"

#include "check.hpp"
#include "device.hpp"

namespace vkt {

bool PassTimer::available(const Device& device, uint32_t family) {
    return device.info.queueFamilies[family].timestampValidBits > 0 && device.info.limits.timestampPeriod > 0;
}

TimestampScale::TimestampScale(const Device& device, uint32_t family)
    : msPerTick(double(device.info.limits.timestampPeriod) * 1e-6) {
    const uint32_t bits = device.info.queueFamilies[family].timestampValidBits;
    mask = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
}

PassTimer::PassTimer(const Device& device, uint32_t family, uint32_t maxPasses)
    : pool_(device.handle), maxPasses_(maxPasses), scale_(device, family) {
    const VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                     .queryType = VK_QUERY_TYPE_TIMESTAMP,
                                     .queryCount = 2 * maxPasses};
    VK_CHECK(vkCreateQueryPool(device.handle, &info, nullptr, &pool_.handle));
    passes_.reserve(maxPasses);
    ticks_.resize(2 * maxPasses);
}

void PassTimer::reset(VkCommandBuffer cmd, uint64_t frameNumber) {
    if (!pool_.handle) return;
    vkCmdResetQueryPool(cmd, pool_, 0, 2 * maxPasses_);
    passes_.clear();
    frameNumber_ = frameNumber;
}

// A timestamp at ALL_COMMANDS is written once every command before it has finished: the pass's
// first one marks where the work before it ends, its second where the pass's own work ends.
void PassTimer::begin(VkCommandBuffer cmd, const char* name) {
    if (!pool_.handle || passes_.size() >= maxPasses_) return;
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, uint32_t(2 * passes_.size()));
    passes_.push_back(name);
}

void PassTimer::end(VkCommandBuffer cmd) {
    if (!pool_.handle || passes_.empty()) return;
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, uint32_t(2 * passes_.size() - 1));
    pending_ = true;
}

void PassTimer::collect(const std::function<void(uint64_t, const char*, double)>& each) {
    if (!pending_) return;
    pending_ = false;
    // Called only once the work has finished, so the results are available: no WAIT_BIT, which
    // could otherwise stall on a frame still in flight.
    const uint32_t count = uint32_t(2 * passes_.size());
    const VkResult r = vkGetQueryPoolResults(pool_.parent, pool_, 0, count, count * sizeof(uint64_t), ticks_.data(),
                                             sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    if (r == VK_NOT_READY) return; // cannot happen after the fence; never block for it
    VK_CHECK(r);
    for (size_t p = 0; p < passes_.size(); ++p)
        each(frameNumber_, passes_[p], scale_.ms(ticks_[2 * p], ticks_[2 * p + 1]));
}

} // namespace vkt
