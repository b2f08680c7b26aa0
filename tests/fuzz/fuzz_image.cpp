// Fuzzes chapter 08's image loading: stb_image as the chapters build it, and the checks around it.
#include "error.hpp"
#include "fuzz_input.hpp"
#include "texture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const vkt::Image8 image = vkt::loadImageFile(vkt::fuzz::writeInput(data, size, ".img"));
        if (image.rgba.size() != size_t(image.width) * image.height * 4) __builtin_trap();
    } catch (const vkt::Error&) {
    }
    return 0;
}
