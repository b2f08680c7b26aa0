// The error model shared by every chapter (design.md, "Errors").
//
// Every failure that is not an expected Vulkan result becomes one vkt::Error carrying one readable
// line: which call or which file failed and why. vkt::UsageError is the same for a bad command
// line. vkt::runChapter (app.hpp) turns them into exit codes 1 and 2.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace vkt {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// "VK_ERROR_OUT_OF_DATE_KHR" for VK_ERROR_OUT_OF_DATE_KHR; the number for an unknown value.
std::string resultName(VkResult result);

// Throws vkt::Error naming the call text, the source location and the result.
[[noreturn]] void throwVkError(VkResult result, const char* callText, const char* file, int line);

} // namespace vkt

//> vk-check
// Always on, in every build type: a Vulkan call that fails reports itself and where it was made.
// Success codes other than VK_SUCCESS (VK_SUBOPTIMAL_KHR, VK_NOT_READY, ...) are not errors; the
// few calls that return them are checked by hand where they occur.
#define VK_CHECK(expr)                                                                                                 \
    do {                                                                                                               \
        const VkResult vktCheckResult = (expr);                                                                        \
        if (vktCheckResult < 0) ::vkt::throwVkError(vktCheckResult, #expr, __FILE__, __LINE__);                        \
    } while (false)
//< vk-check
