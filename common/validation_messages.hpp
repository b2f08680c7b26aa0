// How a validation message is reported: printed as "[<kind> <level>] text" and counted by its
// severity, so that runChapter (app.hpp) ends a --validation strict run with exit code 3.
//
// harness: safe to skip on a first read. Chapter 01's debug callback hands each message here.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace vkt {

// `kind`: "validation", "performance", "general" or "loader". The loader's own messages (a layer
// named in VK_INSTANCE_LAYERS, a driver manifest it skipped) say something about the machine, not
// about the program: printed with their source, but not counted, so they cannot fail a strict run.
void reportValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* kind,
                             const std::string& text);

// A message that could not be reported (out of memory to copy or print it): it still counts.
void countLostValidationMessage(const char* kind);

} // namespace vkt
