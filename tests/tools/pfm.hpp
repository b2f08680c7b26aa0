// Tests: reads the PFM files that --output-float writes ("PF", width height, a negative scale for
// little-endian, rows bottom first) into rows top to bottom.
#pragma once

#include "error.hpp"
#include "image_io.hpp"

#include <fstream>
#include <string>

namespace vkt::test {

inline FloatImage readPfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    double scale = 0;
    FloatImage p;
    if (!(in >> magic >> p.width >> p.height >> scale) || magic != "PF" || scale >= 0 || p.width == 0 ||
        p.height == 0 || p.width > 65536 || p.height > 65536)
        throw Error(path + ": not a little-endian colour PFM");
    in.get();
    p.rgb.resize(size_t(p.width) * p.height * 3);
    for (size_t y = p.height; y-- > 0;) // the file's first row is the bottom one
        in.read(reinterpret_cast<char*>(&p.rgb[y * p.width * 3]), std::streamsize(p.width) * 12);
    if (!in) throw Error(path + ": truncated");
    return p;
}

} // namespace vkt::test
