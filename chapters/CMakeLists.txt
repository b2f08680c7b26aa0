# Each chapter folder holds its program and the files of the concept it teaches; the folder of
# chapter N is the difference from chapter N-1.
set(chapters 01_instance 02_device 03_swapchain 04_render_pass 05_shaders 06_pipeline)
if(NOT VKT_LESSON_ONLY) # the lesson-only build stops at the first triangle
  list(APPEND chapters 07_buffers 08_textures 09_depth 10_pbr 11_compute_particles)
endif()
foreach(chapter IN LISTS chapters)
  add_subdirectory(${chapter})
endforeach()
