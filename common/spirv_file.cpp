// support: safe to skip on a first read. SPIR-V files read and checked before a driver sees them (spirv_file.hpp).
#include "spirv_file.hpp"

#include "app.hpp"
#include "error.hpp"
#include "image_io.hpp"
#include "untrusted.hpp"

#include <spirv-tools/libspirv.hpp>

#include <algorithm>
#include <cstring>
#include <map>

namespace vkt {

namespace {

const char* stageName(uint32_t executionModel) {
    switch (executionModel) {
    case 0: return "vertex";
    case 4: return "fragment";
    case 5: return "compute";
    default: return "another stage";
    }
}

uint32_t executionModel(VkShaderStageFlagBits stage) {
    switch (stage) {
    case VK_SHADER_STAGE_VERTEX_BIT: return 0;
    case VK_SHADER_STAGE_FRAGMENT_BIT: return 4;
    case VK_SHADER_STAGE_COMPUTE_BIT: return 5;
    default: throw Error("loadSpirv: the chapters load vertex, fragment and compute shaders only");
    }
}

// A literal string starting at words[first], NUL-terminated within `count` words.
std::string literal(const std::vector<uint32_t>& words, size_t first, size_t end) {
    std::string text;
    for (size_t w = first; w < end; ++w)
        for (int byte = 0; byte < 4; ++byte) {
            const char c = static_cast<char>((words[w] >> (8 * byte)) & 0xff);
            if (c == '\0') return text;
            text += c;
        }
    return text;
}

} // namespace

//> load-spirv
SpirvShader loadSpirv(const std::string& path, VkShaderStageFlagBits stage) {
    // Read like every other file (a FIFO or a folder refused with its reason, never opened).
    const std::vector<uint8_t> bytes = readFileBytes(path, "shader", uint64_t(64) << 20);
    const std::string name = "shader " + printable(path, 300);
    if (bytes.size() % 4 != 0)
        throw Error(name + ": size " + std::to_string(bytes.size()) + " bytes is not a multiple of 4");
    if (bytes.size() < 20)
        throw Error(name + ": " + std::to_string(bytes.size()) + " bytes is shorter than the 20-byte SPIR-V header");
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    return checkSpirv(path, stage, std::move(words));
}

SpirvShader checkSpirv(const std::string& path, VkShaderStageFlagBits stage, std::vector<uint32_t> code) {
    const std::string name = "shader " + printable(path, 300);
    if (code.size() < 5) throw Error(name + ": shorter than the 20-byte SPIR-V header");
    SpirvShader shader{path, stage, std::move(code), {}, {}};
    const std::vector<uint32_t>& words = shader.words;
    constexpr uint32_t kMagic = 0x07230203;
    if (words[0] != kMagic) {
        char found[16];
        std::snprintf(found, sizeof found, "0x%08x", words[0]);
        throw Error(name + ": not SPIR-V (magic number " + found + ", expected 0x07230203)");
    }
    const uint32_t major = (words[1] >> 16) & 0xff, minor = (words[1] >> 8) & 0xff;
    if (major != 1 || minor > 6)
        throw Error(name + ": unsupported SPIR-V version " + std::to_string(major) + "." + std::to_string(minor));
    // Walk the instructions: each starts with (word count << 16 | opcode).
    for (size_t i = 5; i < words.size();) {
        const uint32_t count = words[i] >> 16;
        if (count == 0) throw Error(name + ": instruction at word " + std::to_string(i) + " has length 0");
        if (i + count > words.size())
            throw Error(name + ": truncated (the instruction at word " + std::to_string(i) + " runs past the end)");
        i += count;
    }

    // The validator checks everything else the specification requires of a module: drivers are
    // not required to, and the validation layer itself has crashed on invalid modules.
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
    std::string problem;
    tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&, const char* message) {
        if (problem.empty()) problem = message;
    });
    if (!tools.Validate(words))
        throw Error(name +
                    ": invalid SPIR-V: " + (problem.empty() ? "rejected by the validator" : printable(problem, 300)));

    // The entry point and the interface: OpEntryPoint (15), OpDecorate (71) Location (30) and
    // BuiltIn (11), OpVariable (59) in the Input (1) or Output (3) storage class.
    std::vector<std::string> entryPoints;
    bool found = false;
    std::map<uint32_t, uint32_t> locations;
    std::vector<std::pair<uint32_t, uint32_t>> variables; // id, storage class
    for (size_t i = 5; i < words.size(); i += words[i] >> 16) {
        const uint32_t count = words[i] >> 16, opcode = words[i] & 0xffff;
        if (opcode == 15 && count >= 4) {
            const std::string entry = literal(words, i + 3, i + count);
            entryPoints.push_back(std::string(stageName(words[i + 1])) + " " + quote(entry, 60, '\''));
            found = found || (words[i + 1] == executionModel(stage) && entry == "main");
        } else if (opcode == 71 && count >= 4 && words[i + 2] == 30) {
            locations[words[i + 1]] = words[i + 3];
        } else if (opcode == 59 && count >= 4 && (words[i + 3] == 1 || words[i + 3] == 3)) {
            variables.emplace_back(words[i + 2], words[i + 3]);
        }
    }
    if (!found) {
        std::string list;
        for (const std::string& e : entryPoints) list += (list.empty() ? "" : ", ") + e;
        throw Error(name + ": no entry point 'main' for the " + stageName(executionModel(stage)) +
                    " stage (it has: " + (list.empty() ? "none" : list) + ")");
    }
    for (const auto& [id, storage] : variables) {
        const auto location = locations.find(id);
        if (location == locations.end()) continue; // a built-in such as gl_Position
        (storage == 1 ? shader.inputLocations : shader.outputLocations).push_back(location->second);
    }
    return shader;
}
//< load-spirv

std::string shaderDirectory(const Options& options) {
    if (options.has("--shader-dir")) return options.value("--shader-dir", "");
    return buildDirectory() + "/shaders";
}

void checkShaderInterface(const SpirvShader* vertex, const std::vector<VkVertexInputAttributeDescription>& attributes,
                          const SpirvShader* fragment) {
    if (vertex) {
        if (vertex->stage != VK_SHADER_STAGE_VERTEX_BIT)
            throw Error("shader " + printable(vertex->path, 300) +
                        ": loaded for another stage, used as the vertex shader");
        for (uint32_t location : vertex->inputLocations) {
            const bool fed =
                std::any_of(attributes.begin(), attributes.end(),
                            [&](const VkVertexInputAttributeDescription& a) { return a.location == location; });
            if (!fed)
                throw Error("shader " + printable(vertex->path, 300) + ": the vertex shader reads location " +
                            std::to_string(location) + ", which the pipeline's vertex input does not provide (" +
                            std::to_string(attributes.size()) + " attribute(s))");
        }
    }
    if (fragment) {
        if (fragment->stage != VK_SHADER_STAGE_FRAGMENT_BIT)
            throw Error("shader " + printable(fragment->path, 300) +
                        ": loaded for another stage, used as the fragment shader");
        for (uint32_t location : fragment->outputLocations)
            if (location != 0)
                throw Error("shader " + printable(fragment->path, 300) + ": the fragment shader writes location " +
                            std::to_string(location) + ", but the render pass has one colour attachment");
    }
}

} // namespace vkt
