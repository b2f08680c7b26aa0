// A planted harness file: it leaves the reading path, and it records a draw, which only a lesson may.
//
// harness: safe to skip on a first read.
#pragma once

#include <vulkan/vulkan.h>

// Named in a comment, vkCreateDevice is no call; named in a string, "vkCreateDevice" is no look-up.
inline const char* plantedName = "the vkCreateDevice call";

inline void plantedDraw(VkCommandBuffer commandBuffer) {
    vkCmdDraw(commandBuffer, 3, 1, 0, 0);
}
// It also includes a lesson file that nothing else includes: no reading path would count it.
#include "planted_lesson.hpp"
