# Chapter 05: the concept's library target (this folder's files) and the chapter program.
vkt_add_module(shaders CHAPTER 05 SOURCES shader.cpp descriptors.cpp submitter.cpp DEPS render_pass)
vkt_add_chapter(05_shaders MODULES shaders)
add_dependencies(05_shaders spirv)
