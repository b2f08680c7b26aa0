#include "shader.hpp"

#include "app.hpp"
#include "error.hpp"

#include <filesystem>
#include <fstream>

namespace vkt {

//> load-spirv
std::vector<uint32_t> loadSpirv(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw Error("shader " + path + ": no such file");
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) throw Error("shader " + path + ": cannot read its size: " + ec.message());
    if (bytes == 0) throw Error("shader " + path + ": the file is empty");
    if (bytes % 4 != 0)
        throw Error("shader " + path + ": size " + std::to_string(bytes) + " bytes is not a multiple of 4");
    if (bytes < 20)
        throw Error("shader " + path + ": " + std::to_string(bytes) +
                    " bytes is shorter than the 20-byte SPIR-V header");

    std::vector<uint32_t> words(bytes / 4);
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(bytes)))
        throw Error("shader " + path + ": read failed");
    constexpr uint32_t kMagic = 0x07230203;
    if (words[0] != kMagic) {
        char found[16];
        std::snprintf(found, sizeof found, "0x%08x", words[0]);
        throw Error("shader " + path + ": not SPIR-V (magic number " + found + ", expected 0x07230203)");
    }
    const uint32_t major = (words[1] >> 16) & 0xff, minor = (words[1] >> 8) & 0xff;
    if (major != 1 || minor > 6)
        throw Error("shader " + path + ": unsupported SPIR-V version " + std::to_string(major) + "." +
                    std::to_string(minor));
    // Walk the instructions: each starts with (word count << 16 | opcode).
    for (size_t i = 5; i < words.size();) {
        const uint32_t count = words[i] >> 16;
        if (count == 0) throw Error("shader " + path + ": instruction at word " + std::to_string(i) + " has length 0");
        if (i + count > words.size())
            throw Error("shader " + path + ": truncated (the instruction at word " + std::to_string(i) +
                        " runs past the end)");
        i += count;
    }
    return words;
}
//< load-spirv

std::string shaderDirectory(const Options& options) {
    if (options.has("--shader-dir")) return options.value("--shader-dir", "");
    return buildDirectory() + "/shaders";
}

ShaderModule createShaderModule(VkDevice device, const std::vector<uint32_t>& code) {
    const VkShaderModuleCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO, .codeSize = code.size() * 4, .pCode = code.data()};
    ShaderModule module(device);
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module.handle));
    return module;
}

} // namespace vkt
