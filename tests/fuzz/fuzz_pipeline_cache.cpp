// Fuzzes chapter 07's pipeline cache file: the project's header and checksum, then Vulkan's header.
#include "checked_file.hpp"
#include "error.hpp"
#include "fuzz_input.hpp"
#include "pipeline_cache.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const char* problem = nullptr;
    const std::vector<char> body = vkt::readPipelineCacheFile(vkt::fuzz::writeInput(data, size, ".bin"), problem);
    if (!body.empty() && problem) __builtin_trap(); // data, or a reason: never both
    VkPhysicalDeviceProperties props{};
    props.vendorID = 0x10005;
    if (!body.empty()) (void)vkt::pipelineCacheProblem(body, props);
    return 0;
}
