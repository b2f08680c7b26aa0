// How a validation message is reported: printed as "[<kind> <level>] text" and counted by its
// severity, so that runChapter (app.hpp) ends a --validation strict run with exit code 3.
//
// harness: safe to skip on a first read. Chapter 01's debug callback hands each message here, and
// holds them back while the instance is being created.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace vkt {

// A message that could not be reported (out of memory to copy or print it): it still counts.
void countLostValidationMessage(const char* kind);

// Messages that arrive while the instance is being created are held back: if creation fails, one
// error line names the cause and quotes the loader's first message instead of a cascade of lines.
// The state is the process's, not an instance's, so the debug callback needs no user data that
// must outlive the instance. holdValidationMessages() starts holding; releaseValidationMessages()
// reports what was held, and from then on every message as it comes; dropValidationMessages()
// forgets them (creation failed, and its one error says why) and hands back the first one's text
// ("" when none). Neither allocates before the holding has stopped, so neither can leave it on.
void holdValidationMessages();
void releaseValidationMessages();
std::string dropValidationMessages();
// A message from the debug callback: held, or reported at once. `kind`: "validation",
// "performance", "general" or "loader". The loader's own messages (a layer named in
// VK_INSTANCE_LAYERS, a driver manifest it skipped) say something about the machine, not about the
// program: printed with their source, but not counted, so they cannot fail a strict run.
void deliverValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* kind, std::string text);

} // namespace vkt
