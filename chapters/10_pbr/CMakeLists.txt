# Chapter 10: the concept's library target (this folder's files) and the chapter program.
find_package(nlohmann_json REQUIRED)
# The live overlay (overlay.cpp): Debian's Dear ImGui, whose library holds the Vulkan backend.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# SPIRV-Tools' optimizer specializes the fragment shader per variant (effects.cpp); it needs
# SPIRV-Tools itself after it on the link line.
find_library(VKT_SPIRV_TOOLS_OPT NAMES SPIRV-Tools-opt REQUIRED)
vkt_add_module(pbr CHAPTER 10 SOURCES scene.cpp scene_json.cpp geometry.cpp gltf.cpp gltf_reader.cpp tiny_gltf.cpp environment.cpp effects.cpp settings.cpp renderer.cpp pipelines.cpp passes.cpp multisample.cpp overlay.cpp knobs.cpp
               DEPS depth LIBS nlohmann_json::nlohmann_json ${VKT_SPIRV_TOOLS_OPT} ${VKT_SPIRV_TOOLS} PkgConfig::IMGUI glfw)
# tinygltf is one header from Debian (libtinygltf-dev); its implementation is compiled here.
target_compile_definitions(vkt_pbr PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
set_source_files_properties(tiny_gltf.cpp PROPERTIES COMPILE_OPTIONS "-w")
vkt_add_chapter(10_pbr MODULES pbr)
add_dependencies(10_pbr spirv assets)
