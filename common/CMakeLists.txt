# common/: what is not a lesson (the error types, options and exit codes, file safety and
# writing, image files, the timings file). Every chapter's concept lives in its own
# folder under chapters/; README.md beside this file is the map.
vkt_add_module(base CHAPTER 00 SOURCES options.cpp app.cpp image_io.cpp untrusted.cpp checked_file.cpp sample_stats.cpp stb_image_write.cpp
               LIBS Vulkan::Vulkan vkt_stb_headers)
set_source_files_properties(stb_image_write.cpp PROPERTIES COMPILE_OPTIONS "-w") # a third-party header
