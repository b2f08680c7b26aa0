# Chapter 06: the concept's library target (this folder's files) and the chapter program.
vkt_add_module(pipeline CHAPTER 06 SOURCES pipeline.cpp DEPS shaders)
vkt_add_chapter(06_pipeline MODULES pipeline)
add_dependencies(06_pipeline spirv)
