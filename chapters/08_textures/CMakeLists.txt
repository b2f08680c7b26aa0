# Chapter 08: the concept's library target (this folder's files) and the chapter program.
vkt_add_module(textures CHAPTER 08 SOURCES texture.cpp DEPS buffers)
vkt_add_chapter(08_textures MODULES textures)
add_dependencies(08_textures spirv assets)
