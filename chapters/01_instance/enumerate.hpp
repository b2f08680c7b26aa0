// Vulkan's two-call idiom, written once: ask for the count, allocate, ask for the items. When the
// list grew between the two calls the second returns VK_INCOMPLETE, and we ask again.
#pragma once

#include "check.hpp"

#include <cstdint>
#include <type_traits>
#include <vector>

namespace vkt {

//> enumerate
// `call(uint32_t* count, T* items)` wraps one vkEnumerate*/vkGet* function; `name` names it in errors.
template <typename T, typename Call> std::vector<T> enumerate(const char* name, Call&& call) {
    for (;;) {
        uint32_t count = 0;
        if constexpr (std::is_void_v<decltype(call(&count, static_cast<T*>(nullptr)))>) {
            call(&count, nullptr); // the vkGet* queries cannot fail
            std::vector<T> items(count);
            call(&count, items.data());
            items.resize(count);
            return items;
        } else {
            VkResult result = call(&count, nullptr);
            if (result < 0) throwVkError(result, name, __FILE__, __LINE__);
            std::vector<T> items(count);
            result = call(&count, items.data());
            if (result == VK_INCOMPLETE) continue;
            if (result < 0) throwVkError(result, name, __FILE__, __LINE__);
            items.resize(count);
            return items;
        }
    }
}
//< enumerate

} // namespace vkt
