# Each chapter folder holds its program and the files of the concept it teaches; the folder of
# chapter N is the difference from chapter N-1.
foreach(chapter 01_instance 02_device 03_swapchain 04_render_pass 05_shaders 06_pipeline 07_buffers 08_textures 09_depth 10_pbr 11_compute_particles)
  add_subdirectory(${chapter})
endforeach()
