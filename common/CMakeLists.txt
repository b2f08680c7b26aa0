# common/: what is not a lesson (the error types, options and exit codes, file safety and
# writing, image files, the timings file, SPIR-V files checked before use). Every chapter's concept lives in its own
# folder under chapters/; README.md beside this file is the map.
# SPIRV-Tools' validator (Debian: spirv-tools), linked statically from its library.
find_library(VKT_SPIRV_TOOLS NAMES SPIRV-Tools REQUIRED)
vkt_add_module(base CHAPTER 00 SOURCES options.cpp app.cpp address_space.cpp image_io.cpp image_size.cpp outputs.cpp untrusted.cpp checked_file.cpp sample_stats.cpp spirv_file.cpp validation_messages.cpp vk_text.cpp
               stb_image.cpp stb_image_write.cpp LIBS Vulkan::Vulkan vkt_stb_headers ${VKT_SPIRV_TOOLS})
set_source_files_properties(stb_image.cpp stb_image_write.cpp PROPERTIES COMPILE_OPTIONS "-w") # a third-party header
# The window system's side of a window (GLFW), for chapter 03 and after.
vkt_add_module(window CHAPTER 00 SOURCES glfw_window.cpp DEPS base LIBS glfw)
