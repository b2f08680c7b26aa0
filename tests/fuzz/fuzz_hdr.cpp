// Fuzzes chapter 10's Radiance HDR decoder (flat and run-length-encoded scanlines).
#include "environment.hpp"
#include "error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const vkt::HdrImage image = vkt::decodeRadianceHdr("fuzz.hdr", std::vector<uint8_t>(data, data + size));
        if (image.rgb.size() != size_t(image.width) * image.height * 3) __builtin_trap();
    } catch (const vkt::Error&) {
    }
    return 0;
}
