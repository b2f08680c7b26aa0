// Reading a frame's image back to the host: what --output and --output-float are made from.
//
// harness: safe to skip on a first read. The frame loop reads back through frame_harness.hpp;
// chapter 10 reads back its HDR target with the same function.
#pragma once

#include "barriers.hpp"
#include "memory.hpp"

#include <vulkan/vulkan.h>

namespace vkt {

class Device;

// Records the read-back of a colour image into a host-visible buffer (grown to fit): a barrier
// from `from` to TRANSFER_SRC_OPTIMAL, the copy, and the barrier that makes the copy visible to the
// host, which reads it after the frame's fence. The image is left in TRANSFER_SRC_OPTIMAL.
void recordReadback(const Device& device, VkCommandBuffer cmd, VkImage image, const ImageState& from, VkExtent2D extent,
                    VkDeviceSize texelBytes, Buffer& buffer);

} // namespace vkt
