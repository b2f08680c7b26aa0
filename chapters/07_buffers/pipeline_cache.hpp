// Chapter 07: the pipeline cache, kept between runs in the user's cache folder. From this chapter
// on every program makes its pipelines through one: a driver that compiled a pipeline before
// finds it there instead of compiling it again.
#pragma once

#include "owner.hpp"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace vkt {

class Device;

// Why Vulkan's own header of cache `data` says it is not for this device and driver, or nullptr.
const char* pipelineCacheProblem(const std::vector<char>& data, const VkPhysicalDeviceProperties& props);

// A VkPipelineCache loaded from and saved to <cache dir>/vulkan-chapters/pipeline-<vendor>-<device>.bin.
// A file whose header belongs to another device or driver, or is corrupt, is ignored with a warning.
class PipelineCache {
  public:
    explicit PipelineCache(const Device& device);
    ~PipelineCache(); // takes the cache's data, destroys the cache, then saves the data to the file

    DeviceObject<VkPipelineCache, vkDestroyPipelineCache> handle;
    std::string path;
    bool loaded = false; // a valid cache file was used
};

} // namespace vkt
