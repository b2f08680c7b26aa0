// Chapter 03: writing a read-back frame to disk. Files are written to a temporary name and renamed,
// so a failed run never leaves a half-written image behind.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vkt {

// 8-bit RGBA, rows top to bottom.
struct Image8 {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

void writePng(const std::string& path, const Image8& image);
// Linear RGB float32, as the PFM format wants it (rows bottom to top, little-endian scale -1).
void writePfm(const std::string& path, uint32_t width, uint32_t height, const std::vector<float>& rgb);

// The linear RGB floats of an sRGB-encoded image (alpha dropped), for --output-float.
std::vector<float> decodeToLinear(const Image8& image);

double srgbToLinear(double encoded); // encoded in [0, 1]
double linearToSrgb(double linear);  // linear in [0, 1]

} // namespace vkt
