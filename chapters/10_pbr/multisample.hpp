// Chapter 10: multisampling with a resolve, added to chapter 04's render pass description. The
// HDR pass renders into a multisampled colour image and resolves it into the HDR image at the end
// of the pass; chapter 06's pipeline description already carries the sample count.
#pragma once

#include "render_pass.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>

namespace vkt {

//> add-multisampling
// Makes attachment 0 of chapter 04's pass multisampled and adds a single-sample resolve target
// after the attachments already there: the framebuffer then lists the multisampled image first
// and the target image at the returned index.
uint32_t addMultisampling(RenderPassDesc& desc, VkSampleCountFlagBits samples);
//< add-multisampling

} // namespace vkt
