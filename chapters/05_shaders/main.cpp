// Chapter 05: GLSL to SPIR-V, shader modules, specialization constants.
//
// Adds: SPIR-V compiled at build time (cmake/VktShaders.cmake), loaded and checked before use,
// a shader module, and a compute pipeline whose pattern is chosen by specialization constants.
// The compute shader writes into a storage image that is read back to PNG: the shader path proven
// end to end before graphics pipelines arrive. Always headless; it needs no window or frame loop,
// so it takes only --size and --output of the rendering flags. New here (shader.*): SPIR-V
// loading, shader modules, specialization constants, the owners of the objects a pipeline is
// made of, one-off submission (submitter.*), and device memory: the image and the buffer it is
// copied into, each with an allocation of its own (memory.*). Builds on chapters 01-04.
#include "app.hpp"
#include "barriers.hpp"
#include "descriptors.hpp"
#include "device.hpp"
#include "error.hpp"
#include "image_io.hpp"
#include "instance.hpp"
#include "memory.hpp"
#include "shader.hpp"
#include "submitter.hpp"
#include "untrusted.hpp"

#include <cstdio>

namespace {

const vkt::ChapterInfo kChapter{
    .name = "05_shaders",
    .summary = "Runs a compute shader that writes a pattern (chosen by specialization constants) and saves it as PNG.",
    .groups = vkt::kDeviceFlags | vkt::kImageFlags,
    .extraFlags = {{"--pattern", "checker|rings|gradient", "which pattern the shader writes (default checker)"},
                   {"--cell", "N", "checker cell size or ring period in pixels, 1..4096 (default 16)"},
                   vkt::kShaderDirFlag},
};

int patternIndex(const std::string& name) {
    if (name == "checker") return 0;
    if (name == "rings") return 1;
    if (name == "gradient") return 2;
    throw vkt::UsageError("--pattern expects checker, rings or gradient, got " + vkt::quote(name, 120, '\''));
}

void run(const vkt::Options& options) {
    const int pattern = patternIndex(options.value("--pattern", "checker"));
    const int cell = static_cast<int>(options.uintValue("--cell", 16, 1, 4096));
    const vkt::Extent2D size = options.size.value_or(vkt::Extent2D{256, 256});

    //> load
    // Check the SPIR-V before any Vulkan object exists: a bad file is one clear error.
    const std::string spvPath = vkt::shaderDirectory(options) + "/pattern.comp.spv";
    const vkt::SpirvShader spirv = vkt::loadSpirv(spvPath, VK_SHADER_STAGE_COMPUTE_BIT);
    //< load

    vkt::Instance instance = vkt::createInstance({.appName = kChapter.name, .validation = options.validation});
    vkt::Device device = vkt::selectAndCreateDevice(
        instance.handle, VK_NULL_HANDLE, {.requiredFeatures = {vkt::Feature::Synchronization2}}, options.device);
    const VkDevice dev = device.handle;
    vkt::Image image = vkt::createImage2D(device, {size.width, size.height}, VK_FORMAT_R8G8B8A8_UNORM,
                                          VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    vkt::Buffer readback = vkt::createBuffer(device, VkDeviceSize(size.width) * size.height * 4,
                                             VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);

    //> pipeline
    // The shader sees one storage image at binding 0. descriptors.cpp (this folder) creates the
    // set layout and the pool, shader.cpp the pipeline layout; each call returns an owner that
    // destroys its object when it goes.
    const std::vector<VkDescriptorSetLayoutBinding> bindings = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    const vkt::DescriptorSetLayout setLayout = vkt::createSetLayout(dev, bindings);
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(dev, {setLayout});

    const vkt::ShaderModule module = vkt::createShaderModule(dev, spirv);
    vkt::Specialization constants;
    constants.set(0, pattern).set(1, cell); // constant_id 0 = PATTERN, 1 = CELL
    // The stage's module, its entry point "main", the constants and the layout (shader.cpp):
    const vkt::Pipeline pipeline = vkt::createComputePipeline(dev, module, layout, &constants);
    //< pipeline

    //> descriptor-set
    const vkt::DescriptorPool pool = vkt::createPoolFor(dev, bindings, 1);
    const VkDescriptorSet set = vkt::allocateSets(dev, pool, setLayout, 1).front();
    const VkDescriptorImageInfo imageInfo{VK_NULL_HANDLE, image.view, VK_IMAGE_LAYOUT_GENERAL};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set,
                                     .dstBinding = 0,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                     .pImageInfo = &imageInfo};
    vkUpdateDescriptorSets(dev, 1, &write, 0, nullptr);
    //< descriptor-set

    //> dispatch
    // One command buffer, recorded, submitted and waited for (submitter.cpp, this folder).
    vkt::Submitter submitter(device);
    submitter.submitAndWait([&](VkCommandBuffer cmd) {
        // Storage images are written in GENERAL layout.
        vkt::imageBarrier(
            cmd, image.handle, {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE},
            {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
        vkCmdDispatch(cmd, (size.width + 7) / 8, (size.height + 7) / 8, 1); // 8x8 invocations per group, rounded up
        vkt::imageBarrier(
            cmd, image.handle,
            {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
            {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
        vkt::copyImageToBuffer(cmd, image.handle, image.extent, readback.handle);
        vkt::copyToHostBarrier(cmd);
    });
    //< dispatch

    std::printf("pattern %s, cell %d, %ux%u\n", options.value("--pattern", "checker").c_str(), cell, size.width,
                size.height);
    if (options.output.empty()) {
        std::printf("no --output given: the image stays on the GPU\n");
    } else {
        readback.invalidate();
        const auto* bytes = static_cast<const uint8_t*>(readback.mapped);
        vkt::writePng(options.output, {size.width, size.height, std::vector<uint8_t>(bytes, bytes + readback.size)});
        std::printf("wrote %s\n", vkt::printable(options.output, 300).c_str());
    }
    // Leaving run(): the owners release in reverse order of creation (the submission was waited
    // for): the submitter's pool and fence, the descriptor pool, pipeline, module and layouts, then
    // the buffer, image, device and instance.
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
