# Chapter 05: the concept's library target (this folder's files) and the chapter program.
# Memory is a module of its own: the test harness makes its images and read-back buffers with it.
vkt_add_module(memory CHAPTER 05 SOURCES memory.cpp DEPS swapchain)
vkt_add_module(shaders CHAPTER 05 SOURCES shader.cpp descriptors.cpp submitter.cpp DEPS render_pass memory)
vkt_add_chapter(05_shaders MODULES shaders)
add_dependencies(05_shaders spirv)
