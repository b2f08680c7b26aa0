# Chapter 07: the concept's library target (this folder's files) and the chapter program.
find_package(glm REQUIRED)
vkt_add_module(buffers CHAPTER 07 SOURCES buffers.cpp pipeline_cache.cpp DEPS pipeline LIBS glm::glm)
# One convention for every user of GLM: radians, and Vulkan's 0..1 depth range.
target_compile_definitions(vkt_buffers PUBLIC GLM_FORCE_RADIANS GLM_FORCE_DEPTH_ZERO_TO_ONE)
target_include_directories(vkt_buffers PUBLIC "${PROJECT_SOURCE_DIR}/shaders") # shared.h
vkt_add_chapter(07_buffers MODULES buffers)
add_dependencies(07_buffers spirv)
