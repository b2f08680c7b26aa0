# Chapter 09: the concept's library target (this folder's files) and the chapter program.
find_package(tinyobjloader REQUIRED)
vkt_add_module(depth CHAPTER 09 SOURCES depth.cpp model.cpp orbit_camera.cpp DEPS textures LIBS tinyobjloader::tinyobjloader)
vkt_add_chapter(09_depth MODULES depth)
add_dependencies(09_depth spirv assets)
