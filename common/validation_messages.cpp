// harness: safe to skip on a first read. How a validation message is reported (validation_messages.hpp).
#include "validation_messages.hpp"

#include "app.hpp"
#include "untrusted.hpp"

#include <cstdio>
#include <cstring>

namespace vkt {

void reportValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* kind,
                             const std::string& text) {
    ValidationCounters& counts = validationCounters();
    if (std::strcmp(kind, "loader") == 0) {
        std::fprintf(stderr, "[loader %s] %s\n",
                     (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning",
                     printable(text, 4000, false).c_str()); // it may quote the environment
        return;
    }
    const char* level = "info";
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        level = "error";
        ++counts.errors;
    } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        level = "warning";
        ++counts.warnings;
    } else {
        ++counts.infos;
    }
    std::fprintf(stderr, "[%s %s] %s\n", kind, level, printable(text, 4000, false).c_str());
}

void countLostValidationMessage(const char* kind) {
    if (std::strcmp(kind, "loader") != 0) ++validationCounters().errors;
    std::fputs("[general error] a validation message was lost: out of memory\n", stderr);
}

} // namespace vkt
