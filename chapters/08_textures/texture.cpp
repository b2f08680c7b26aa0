#include "texture.hpp"

#include "check.hpp"
#include "device.hpp"
#include "untrusted.hpp"

#include <stb_image.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace vkt {

//> load-image
namespace {
// What the first bytes say the file is, for a failure stb_image gives no usable reason for.
std::string whatItLooksLike(std::span<const uint8_t> b) {
    auto starts = [&](std::initializer_list<uint8_t> magic) {
        return b.size() >= magic.size() && std::equal(magic.begin(), magic.end(), b.begin());
    };
    const char* kind = starts({0x89, 'P', 'N', 'G'}) ? "PNG"
                       : starts({0xff, 0xd8, 0xff})  ? "JPEG"
                       : starts({'B', 'M'})          ? "BMP"
                                                     : nullptr;
    return std::to_string(b.size()) + " bytes" + (kind ? std::string(" that start as a ") + kind + " file does" : "");
}

// stb_image's reasons are terse, and may be missing: say what they mean. For a PNG chunk it does
// not know, the reason is the chunk's type; in a truncated or damaged file that type is whatever
// bytes were there, which may be nothing at all or control characters.
std::string explainFailure(const char* stbReason, std::span<const uint8_t> bytes) {
    const std::string reason = stbReason ? stbReason : "";
    if (reason.size() < 4 || reason.find("PNG chunk not known") != std::string::npos)
        return "the file is truncated or corrupt: the decoder stopped at a chunk it cannot read" +
               (reason.size() < 4 ? std::string() : " (type " + quote(reason.substr(0, 4)) + ")") + "; it is " +
               whatItLooksLike(bytes);
    if (reason == "unknown image type") return "not an image in a format stb_image reads here (PNG, JPEG, BMP, TGA)";
    if (reason == "outofdata" || reason == "bad zlib header" || reason == "no IDAT" || reason == "bad huffman code")
        return "the file is truncated or corrupt (" + reason + ")";
    if (reason == "0-pixel image" || reason == "0-sized image") return "it has no pixels (" + reason + ")";
    if (reason == "too large") return "it is larger than 16384 pixels on a side";
    return "cannot decode it (" + reason + ")";
}
constexpr uint64_t kMaxPixels = uint64_t(1) << 26;    // 64 Mpixel: 256 MiB of RGBA8
constexpr uint64_t kMaxFileBytes = uint64_t(1) << 30; // no image format here needs more for 64 Mpixel
} // namespace

Image8 decodeImage(const std::string& name, std::span<const uint8_t> span) {
    const uint8_t* bytes = span.data();
    const size_t size = span.size();
    if (size == 0) throw Error("image " + name + ": the file is empty");
    if (size > size_t(INT32_MAX)) throw Error("image " + name + ": larger than 2 GiB");
    const int length = static_cast<int>(size);
    // The header first: a few bytes can declare billions of pixels, and decoding before checking
    // would spend minutes and gigabytes finding out.
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, length, &w, &h, &channels)) {
        // No decoder accepted the header. stbi_info then reports only "unknown image type"; the
        // decoder's own attempt (bounded by STBI_MAX_DIMENSIONS) gives the precise reason.
        stbi_uc* data = stbi_load_from_memory(bytes, length, &w, &h, &channels, STBI_rgb_alpha);
        stbi_image_free(data);
        throw Error("image " + name + ": " + explainFailure(data ? "unknown image type" : stbi_failure_reason(), span));
    }
    if (w <= 0 || h <= 0)
        throw Error("image " + name + ": it has no pixels (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    if (w > 16384 || h > 16384 || uint64_t(w) * uint64_t(h) > kMaxPixels)
        throw Error("image " + name + ": " + std::to_string(w) + "x" + std::to_string(h) +
                    " pixels is more than the chapters load (at most 16384 on a side and 64 Mpixel)");
    stbi_uc* data = stbi_load_from_memory(bytes, length, &w, &h, &channels, STBI_rgb_alpha); // always 4 channels
    if (!data)
        throw Error("image " + name + ": " + explainFailure(stbi_failure_reason(), span) + "; its header declares " +
                    std::to_string(w) + "x" + std::to_string(h) + " pixels");
    Image8 image{static_cast<uint32_t>(w), static_cast<uint32_t>(h), {}};
    image.rgba.assign(data, data + size_t(w) * size_t(h) * 4);
    stbi_image_free(data);
    return image;
}

Image8 loadImageFile(const std::string& path) {
    return decodeImage(path, readFileBytes(path, "image", kMaxFileBytes));
}
//< load-image

uint32_t mipLevelCount(VkExtent2D e) {
    return static_cast<uint32_t>(std::bit_width(std::max(e.width, e.height)));
}

namespace {
const ImageState kShaderRead{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                             VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
VkImageSubresourceRange levels(uint32_t first, uint32_t count) {
    return {VK_IMAGE_ASPECT_COLOR_BIT, first, count, 0, 1};
}
} // namespace

//> create-texture
Texture createTexture(Submitter& submitter, const Image8& pixels, const TextureOptions& options) {
    const Device& device = submitter.device;
    const VkFormat format = options.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
    const VkExtent2D extent{pixels.width, pixels.height};
    if (extent.width > device.info.limits.maxImageDimension2D || extent.height > device.info.limits.maxImageDimension2D)
        throw Error("a " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                    " texture exceeds the device's " + std::to_string(device.info.limits.maxImageDimension2D) +
                    " pixel limit");

    // Blitting between levels with a linear filter must be supported for this format and tiling.
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(device.physical, format, &props);
    const VkFormatFeatureFlags blit = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                      VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    bool mipmaps = options.mipmaps;
    if (mipmaps && (props.optimalTilingFeatures & blit) != blit) {
        std::printf("no mipmaps: the device cannot blit %s images with a linear filter\n",
                    options.srgb ? "R8G8B8A8_SRGB" : "R8G8B8A8_UNORM");
        mipmaps = false;
    }
    const uint32_t mipLevels = mipmaps ? mipLevelCount(extent) : 1;

    Texture t;
    t.mipmapsGenerated = mipmaps;
    t.image =
        createImage2D(device, extent, format,
                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                      VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, mipLevels);
    Buffer staging = createBuffer(device, pixels.rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    std::memcpy(staging.mapped, pixels.rgba.data(), pixels.rgba.size());

    const VkImage image = t.image.handle;
    submitter.submitAndWait([&](VkCommandBuffer cmd) {
        const ImageState transferDst{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                     VK_ACCESS_2_TRANSFER_WRITE_BIT};
        const ImageState transferSrc{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                                     VK_ACCESS_2_TRANSFER_READ_BIT};
        imageBarrier(cmd, image, {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE}, transferDst,
                     levels(0, mipLevels));
        const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                       .imageExtent = {extent.width, extent.height, 1}};
        vkCmdCopyBufferToImage(cmd, staging.handle, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);

        //> mip-chain
        // Level i-1 becomes a blit source once written; level i is its half-size destination.
        // Blits of _SRGB images filter in linear space. Where a level's size is even, each texel of
        // the next is the 2x2 average; where it is odd, the blit's bilinear samples at scaled
        // positions weigh the texels unevenly, and one row or column is only partly represented.
        int32_t w = static_cast<int32_t>(extent.width), h = static_cast<int32_t>(extent.height);
        for (uint32_t i = 1; i < mipLevels; ++i) {
            imageBarrier(cmd, image, transferDst, transferSrc, levels(i - 1, 1));
            const int32_t nw = std::max(w / 2, 1), nh = std::max(h / 2, 1);
            const VkImageBlit blitRegion{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i - 1, 0, 1},
                                         .srcOffsets = {{0, 0, 0}, {w, h, 1}},
                                         .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, 0, 1},
                                         .dstOffsets = {{0, 0, 0}, {nw, nh, 1}}};
            vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blitRegion, VK_FILTER_LINEAR);
            imageBarrier(cmd, image, transferSrc, kShaderRead, levels(i - 1, 1)); // done with level i-1
            w = nw;
            h = nh;
        }
        //< mip-chain
        imageBarrier(cmd, image, transferDst, kShaderRead, levels(mipLevels - 1, 1)); // the last level was only written
    });
    return t;
}
//< create-texture

//> sampler
Sampler createSampler(const Device& device, const SamplerOptions& o) {
    // Anisotropic filtering takes several linear samples along the pixel's footprint: it belongs
    // to linear filtering (with nearest, lavapipe would still blur a 1:1 texture).
    const bool wanted = o.anisotropy > 1.0f && o.filter == VK_FILTER_LINEAR;
    const bool anisotropic = wanted && device.has(Feature::SamplerAnisotropy);
    if (wanted && !anisotropic) std::printf("anisotropic filtering is not available on this device\n");
    const VkSamplerCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
        .magFilter = o.filter,
        .minFilter = o.filter,
        .mipmapMode = o.filter == VK_FILTER_NEAREST ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR,
        .addressModeU = o.addressMode,
        .addressModeV = o.addressModeV.value_or(o.addressMode),
        .addressModeW = o.addressMode,
        .anisotropyEnable = anisotropic ? VK_TRUE : VK_FALSE,
        .maxAnisotropy = anisotropic ? std::min(o.anisotropy, device.info.limits.maxSamplerAnisotropy) : 1.0f,
        .minLod = 0.0f,
        .maxLod = static_cast<float>(o.mipLevels), // without mipmaps only level 0 exists
    };
    Sampler sampler(device.handle);
    VK_CHECK(vkCreateSampler(device.handle, &info, nullptr, &sampler.handle));
    return sampler;
}
//< sampler

void writeSamplerDescriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkImageView view,
                            VkSampler sampler) {
    const VkDescriptorImageInfo info{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set,
                                     .dstBinding = binding,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                     .pImageInfo = &info};
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

Image8 readTextureLevel(Submitter& submitter, const Texture& texture, uint32_t level) {
    const Device& device = submitter.device;
    const VkExtent2D e{std::max(texture.image.extent.width >> level, 1u),
                       std::max(texture.image.extent.height >> level, 1u)};
    Buffer readback = createBuffer(device, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    submitter.submitAndWait([&](VkCommandBuffer cmd) {
        const ImageState src{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                             VK_ACCESS_2_TRANSFER_READ_BIT};
        imageBarrier(cmd, texture.image.handle, kShaderRead, src, levels(level, 1));
        copyImageToBuffer(cmd, texture.image.handle, e, readback.handle, level);
        copyToHostBarrier(cmd);
        imageBarrier(cmd, texture.image.handle, src, kShaderRead, levels(level, 1));
    });
    readback.invalidate();
    const auto* bytes = static_cast<const uint8_t*>(readback.mapped);
    return {e.width, e.height, std::vector<uint8_t>(bytes, bytes + readback.size)};
}

} // namespace vkt
