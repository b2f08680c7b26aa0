// A file of the program's own that must come back exactly as it was written (chapter 07's pipeline
// cache): before the body, a tag, the body's size and an FNV-1a hash of it. A file that is not a
// regular one, too large, truncated, damaged or somebody else's is refused with the reason.
//
// support: safe to skip on a first read. Chapter 07 calls it in one line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vkt {

// The bytes to write for `size` bytes of `data` under the 8-byte `tag`.
std::vector<uint8_t> withChecksum(const char (&tag)[8], const void* data, size_t size);

// The body of such a file at `path`: empty, with `problem` left alone, when there is no file;
// empty with `problem` set when it is not a regular file (never opened then, so a FIFO cannot
// block), larger than `maxBytes`, unreadable, shorter than its header, another tag, a size that
// does not match (all found from the header alone, before the body is read), larger than the
// memory available, or a checksum that does not match. A signal while a large body is read throws
// StopRequested.
std::vector<char> readChecked(const std::string& path, const char (&tag)[8], uint64_t maxBytes, const char*& problem);

// The user's cache folder: $XDG_CACHE_HOME, else $HOME/.cache ("" when neither is set).
std::string userCacheDirectory();

// Chapter 07's pipeline-cache file: <cache folder>/vulkan-chapters/pipeline-<vendor>-<device>.bin,
// "" when there is no cache folder.
std::string pipelineCachePath(uint32_t vendorID, uint32_t deviceID);
// The Vulkan data of such a file, or nothing with `problem` set (readChecked's reasons).
std::vector<char> readPipelineCacheFile(const std::string& path, const char*& problem);
// Writes it all or nothing, its folder created; a failure is a warning, since a cache that cannot
// be saved costs the next run time and nothing else.
void savePipelineCacheFile(const std::string& path, const std::vector<char>& data);

} // namespace vkt
