// harness: safe to skip on a first read. How a validation message is reported (validation_messages.hpp).
#include "validation_messages.hpp"

#include "app.hpp"
#include "untrusted.hpp"

#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

namespace vkt {

namespace {
// Prints one message as "[<kind> <level>] text" and counts it by its severity, a loader's message
// uncounted (deliverValidationMessage).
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

struct Held {
    VkDebugUtilsMessageSeverityFlagBitsEXT severity;
    const char* kind;
    std::string text;
};
struct Holding {
    bool on = false;
    std::vector<Held> messages;
};
Holding& holding() {
    static Holding h; // outlives every instance: the layer may report from inside vkDestroyInstance
    return h;
}
} // namespace

void countLostValidationMessage(const char* kind) {
    if (std::strcmp(kind, "loader") != 0) ++validationCounters().errors;
    std::fputs("[general error] a validation message was lost: out of memory\n", stderr);
}

void holdValidationMessages() {
    holding().on = true;
}

void releaseValidationMessages() {
    Holding& h = holding();
    h.on = false;
    std::vector<Held> held;
    held.swap(h.messages); // no allocation: nothing below can leave the state half released
    for (const Held& m : held) {
        try {
            reportValidationMessage(m.severity, m.kind, m.text);
        } catch (...) { // out of memory to print it: it still counts
            countLostValidationMessage(m.kind);
        }
    }
}

std::string dropValidationMessages() {
    Holding& h = holding();
    h.on = false;
    std::string first = h.messages.empty() ? std::string() : std::move(h.messages.front().text); // no allocation
    h.messages.clear();
    return first;
}

void deliverValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* kind, std::string text) {
    Holding& h = holding();
    if (h.on)
        h.messages.push_back({severity, kind, std::move(text)});
    else
        reportValidationMessage(severity, kind, text);
}

} // namespace vkt
