// Writing results to disk: PNG, PFM and any other bytes, all or nothing. Each file is encoded in
// memory, written to a unique temporary beside its target with every write checked, flushed to
// the disk (fsync), and only then renamed over the target. A run that writes several files
// renames them only once all are on disk. A target that exists and is not a regular file (a
// device such as /dev/null, a FIFO, a symbolic link, a folder) is refused, never replaced.
//
// support: safe to skip on a first read.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vkt {

// 8-bit RGBA, rows top to bottom.
struct Image8 {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

// Linear RGB float32, rows top to bottom.
struct FloatImage {
    uint32_t width = 0, height = 0;
    std::vector<float> rgb;
};

std::vector<uint8_t> encodePng(const Image8& image);
// Linear RGB float32, as the PFM format wants it (rows bottom to top, little-endian scale -1).
std::vector<uint8_t> encodePfm(uint32_t width, uint32_t height, const std::vector<float>& rgb);

struct OutputFile {
    std::string path;
    std::vector<uint8_t> bytes;
};
// Writes every file or none: on any failure (a full disk, a refused target) nothing named in
// `files` is left behind, and the vkt::Error names the file and the reason.
void writeFiles(const std::vector<OutputFile>& files);
void writeFileAtomically(const std::string& path, const std::string& text);
void writePng(const std::string& path, const Image8& image); // writeFiles({{path, encodePng(image)}})

// The whole of a regular file, read for `what` ("image", "scene", ...): vkt::Error "<what> <path>:
// ..." when it is missing, not a regular file, empty, larger than `maxBytes` or unreadable.
std::vector<uint8_t> readFileBytes(const std::string& path, const std::string& what, uint64_t maxBytes);

// The linear RGB floats of an sRGB-encoded image (alpha dropped), for --output-float.
std::vector<float> decodeToLinear(const Image8& image);

double srgbToLinear(double encoded); // encoded in [0, 1]
double linearToSrgb(double linear);  // linear in [0, 1]

// Reads a PNG, JPEG, BMP, TGA, ... file into RGBA8 with stb_image. vkt::Error naming the file and
// the problem when it is missing, not an image, truncated or corrupt, or has no pixels.
Image8 loadImageFile(const std::string& path);
// The same for a file's bytes already in memory (an image inside a glTF buffer); `name` is what
// the error names (escaped there, as every name in a message is).
Image8 decodeImage(const std::string& name, std::span<const uint8_t> bytes);

// A Radiance RGBE (.hdr) file: the "#?RADIANCE" or "#?RGBE" header, FORMAT=32-bit_rle_rgbe, a
// "-Y h +X w" resolution line, then flat or run-length-encoded scanlines. Every length is checked
// against the declared size: vkt::Error naming the file and the problem.
FloatImage loadRadianceHdr(const std::string& path);
FloatImage decodeRadianceHdr(const std::string& name, const std::vector<uint8_t>& bytes);

} // namespace vkt
