# cmake -DROOT=<source dir> -P check_placement.cmake
# Each Vulkan call that a chapter teaches appears in that chapter's folder and in no other folder
# of chapters/, common/ or harness/: the learner who opens the folder sees it, and nobody else writes it again.
set(calls
  "vkCreateInstance=01_instance"
  "vkCreateSwapchainKHR=03_swapchain" "vkAcquireNextImageKHR=03_swapchain" "vkQueuePresentKHR=03_swapchain"
  "vkCreateRenderPass2=04_render_pass" "vkCreateFramebuffer=04_render_pass" "vkCmdBeginRendering=04_render_pass"
  "vkCreateShaderModule=05_shaders" "vkCreateComputePipelines=05_shaders"
  "vkCreateGraphicsPipelines=06_pipeline" "vkCreatePipelineCache=07_buffers"
  "vkCreateDescriptorPool=05_shaders" "vkCreateDescriptorSetLayout=05_shaders" "vkCreatePipelineLayout=05_shaders"
  "vkCreateSampler=08_textures" "vkAllocateMemory=05_shaders" "vkCreateBuffer=05_shaders")
file(GLOB_RECURSE files "${ROOT}/chapters/*.cpp" "${ROOT}/chapters/*.hpp" "${ROOT}/common/*.cpp" "${ROOT}/common/*.hpp"
     "${ROOT}/harness/*.cpp" "${ROOT}/harness/*.hpp")
set(failures 0)
foreach(entry IN LISTS calls)
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 call)
  list(GET pair 1 home)
  set(found_home FALSE)
  foreach(f IN LISTS files)
    file(READ "${f}" text)
    string(FIND "${text}" "${call}" at)
    if(at GREATER -1)
      file(RELATIVE_PATH rel "${ROOT}" "${f}")
      if(rel MATCHES "^chapters/${home}/")
        set(found_home TRUE)
      else()
        message(SEND_ERROR "${call} appears in ${rel}; it belongs to chapters/${home}/ only")
        math(EXPR failures "${failures} + 1")
      endif()
    endif()
  endforeach()
  if(NOT found_home)
    message(SEND_ERROR "${call} does not appear in chapters/${home}/, the chapter that teaches it")
    math(EXPR failures "${failures} + 1")
  endif()
endforeach()
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} misplaced call(s)")
endif()
message(STATUS "every taught call is in its chapter's folder only")
