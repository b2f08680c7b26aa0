// Fuzzes the SPIR-V file loading (common/spirv_file.*): the header and instruction walk, SPIRV-Tools' validator,
// the entry-point check and the interface reflection, for each of the three stages.
#include "error.hpp"
#include "fuzz_input.hpp"
#include "spirv_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = vkt::fuzz::writeInput(data, size, ".spv");
    for (VkShaderStageFlagBits stage :
         {VK_SHADER_STAGE_VERTEX_BIT, VK_SHADER_STAGE_FRAGMENT_BIT, VK_SHADER_STAGE_COMPUTE_BIT}) {
        try {
            const vkt::SpirvShader shader = vkt::loadSpirv(path, stage);
            if (shader.words.empty()) __builtin_trap(); // accepted means: a real module
        } catch (const vkt::Error&) {
        }
    }
    return 0;
}
