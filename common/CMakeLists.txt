# The shared library of the chapters: one target per concept, introduced by the chapter named.
# README.md beside this file is the map.

vkt_add_module(base CHAPTER 01 SOURCES error.cpp options.cpp app.cpp LIBS Vulkan::Vulkan)
vkt_add_module(instance CHAPTER 01 SOURCES instance.cpp DEPS base)
vkt_add_module(device CHAPTER 02 SOURCES device.cpp device_scoring.cpp DEPS instance)

vkt_add_module(swapchain CHAPTER 03 SOURCES window.cpp image_io.cpp swapchain.cpp gpu.cpp frames.cpp render_app.cpp
               DEPS device LIBS glfw PkgConfig::STB)
vkt_add_module(render_pass CHAPTER 04 SOURCES render_pass.cpp DEPS swapchain)
vkt_add_module(shaders CHAPTER 05 SOURCES shader.cpp DEPS render_pass)
vkt_add_module(pipeline CHAPTER 06 SOURCES pipeline.cpp DEPS shaders)
find_package(glm REQUIRED)
vkt_add_module(buffers CHAPTER 07 SOURCES buffers.cpp DEPS pipeline LIBS glm::glm)
# One convention for every user of GLM: radians, and Vulkan's 0..1 depth range.
target_compile_definitions(vkt_buffers PUBLIC GLM_FORCE_RADIANS GLM_FORCE_DEPTH_ZERO_TO_ONE)
target_include_directories(vkt_buffers PUBLIC "${PROJECT_SOURCE_DIR}/shaders") # shared.h
vkt_add_module(textures CHAPTER 08 SOURCES texture.cpp DEPS buffers)
find_package(tinyobjloader REQUIRED)
vkt_add_module(depth CHAPTER 09 SOURCES depth.cpp DEPS textures)
vkt_add_module(model CHAPTER 09 SOURCES model.cpp DEPS depth LIBS tinyobjloader::tinyobjloader)
