#include "image_io.hpp"

#include "error.hpp"

#include <stb_image_write.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace vkt {

namespace {
// Writes through `write(tmpPath)`, then renames over `path`; removes the temporary on failure.
template <typename Write>
void writeAtomically(const std::string& path, Write write) {
    const std::string tmp = path + ".tmp";
    if (!write(tmp)) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw Error("cannot write " + path + ": " + std::strerror(errno));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw Error("cannot write " + path + ": " + ec.message());
    }
}
} // namespace

void writePng(const std::string& path, const Image8& image) {
    writeAtomically(path, [&](const std::string& tmp) {
        errno = 0;
        return stbi_write_png(tmp.c_str(), static_cast<int>(image.width), static_cast<int>(image.height), 4,
                              image.rgba.data(), static_cast<int>(image.width * 4)) != 0;
    });
}

void writePfm(const std::string& path, uint32_t width, uint32_t height, const std::vector<float>& rgb) {
    writeAtomically(path, [&](const std::string& tmp) {
        errno = 0;
        FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) return false;
        bool ok = std::fprintf(f, "PF\n%u %u\n-1.0\n", width, height) > 0;
        for (uint32_t y = height; ok && y-- > 0;) // PFM stores the bottom row first
            ok = std::fwrite(rgb.data() + size_t(y) * width * 3, sizeof(float), size_t(width) * 3, f) == size_t(width) * 3;
        return std::fclose(f) == 0 && ok;
    });
}

std::vector<float> decodeToLinear(const Image8& image) {
    std::vector<float> rgb;
    rgb.reserve(size_t(image.width) * image.height * 3);
    for (size_t i = 0; i < image.rgba.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) rgb.push_back(static_cast<float>(srgbToLinear(image.rgba[i + c] / 255.0)));
    return rgb;
}

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double linearToSrgb(double c) { return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

} // namespace vkt
