#include "pipeline_cache.hpp"

#include "checked_file.hpp"

#include "check.hpp"
#include "device.hpp"
#include "untrusted.hpp"

#include <cstdio>
#include <cstring>
#include <new>

namespace vkt {

const char* pipelineCacheProblem(const std::vector<char>& data, const VkPhysicalDeviceProperties& props) {
    // The header (VkPipelineCacheHeaderVersionOne) says whose cache it is. A driver must reject a
    // foreign cache itself, but checking first gives a clear warning instead of silent slowness.
    VkPipelineCacheHeaderVersionOne header{};
    if (data.size() < sizeof header) return "shorter than its header";
    std::memcpy(&header, data.data(), sizeof header);
    if (header.headerSize < sizeof header || header.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE)
        return "corrupt header";
    if (header.vendorID != props.vendorID || header.deviceID != props.deviceID) return "made for another device";
    if (std::memcmp(header.pipelineCacheUUID, props.pipelineCacheUUID, VK_UUID_SIZE) != 0)
        return "made by another driver version";
    return nullptr;
}

//> cache-header
PipelineCache::PipelineCache(const Device& device) : handle(device.handle) {
    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(device.physical, &props);
    path = pipelineCachePath(props.vendorID, props.deviceID); // support: common/checked_file.hpp
    std::vector<char> data;
    const char* problem = nullptr;
    if (!path.empty()) data = readPipelineCacheFile(path, problem);
    if (!data.empty()) problem = pipelineCacheProblem(data, props);
    if (problem) {
        std::fprintf(stderr, "warning: pipeline cache %s ignored: %s\n", printable(path, 300).c_str(), problem);
        data.clear();
    }
    loaded = !data.empty();
    const VkPipelineCacheCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO,
                                         .initialDataSize = data.size(),
                                         .pInitialData = data.data()};
    VK_CHECK(vkCreatePipelineCache(device.handle, &info, nullptr, &handle.handle));
}
//< cache-header

PipelineCache::~PipelineCache() {
    size_t size = 0;
    std::vector<char> data;
    try { // out of memory in a destructor would end the process: the cache is then not saved
        if (!path.empty() && vkGetPipelineCacheData(handle.parent, handle, &size, nullptr) == VK_SUCCESS && size > 0) {
            data.resize(size);
            // On VK_SUCCESS the second call may write fewer bytes than the first call's maximum;
            // anything else (VK_INCOMPLETE, should the cache have grown in between) saves nothing.
            if (vkGetPipelineCacheData(handle.parent, handle, &size, data.data()) != VK_SUCCESS) size = 0;
            data.resize(size);
        }
    } catch (const std::bad_alloc&) {
        data.clear();
    }
    handle.reset();
    if (!data.empty()) savePipelineCacheFile(path, data);
}

} // namespace vkt
