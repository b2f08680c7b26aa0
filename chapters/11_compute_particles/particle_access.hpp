// Chapter 11: the stages and accesses at which the particle buffers are used, the two sides of
// every barrier on them (particles.cpp creates the buffers, particle_frames.cpp records their use).
#pragma once

#include "buffers.hpp"

namespace vkt {

// The update's reads and writes of the particles.
constexpr BufferAccess kUpdateAccess{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
// What reads the particles between two updates: the draw's vertex input, and the copies of
// --dump-particles.
constexpr BufferAccess kReadersAccess{VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                                      VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT};
// On the compute queue, what reads the particles in the update's own submission: the copies of
// --dump-particles. (A compute queue has no vertex-input stage to name.)
constexpr BufferAccess kCopyReadAccess{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
constexpr BufferAccess kDrawAccess{VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
                                   VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT};

} // namespace vkt
