# Chapter 08: the concept's library target (this folder's files) and the chapter program.
vkt_add_module(textures CHAPTER 08 SOURCES texture.cpp stb_image.cpp DEPS buffers)
set_source_files_properties(stb_image.cpp PROPERTIES COMPILE_OPTIONS "-w") # a third-party header
vkt_add_chapter(08_textures MODULES textures)
add_dependencies(08_textures spirv assets)
