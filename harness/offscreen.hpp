// The images that stand in for a swapchain's where there is no window to present to: a chapter
// run headless renders into these, and the harness reads the last of them back.
//
// harness: safe to skip on a first read. Chapter 03's frame loop makes them in one call, and
// from then on treats them as it treats the swapchain's images (TargetImages, frames.hpp).
#pragma once

#include "memory.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace vkt {

class Device;

// `count` images of `format` and `extent`, each with its own memory and view, usable as a colour
// attachment, as a copy's source (for the read-back) and as whatever `extraUsage` adds.
std::vector<Image> createOffscreenImages(const Device& device, VkExtent2D extent, VkFormat format,
                                         VkImageUsageFlags extraUsage, uint32_t count);

} // namespace vkt
