# vkt_add_shaders(TARGET name SOURCES file.comp ...): compiles GLSL to SPIR-V at build time into
# <build>/shaders/<file>.spv with glslangValidator (SPIR-V 1.5: Vulkan 1.3 targets would emit
# LocalSizeId, which needs the maintenance4 feature), which also writes a depfile so that editing an
# included file recompiles its users. Never committed.
function(vkt_add_shaders target)
  cmake_parse_arguments(S "" "" "SOURCES" ${ARGN})
  if(NOT Vulkan_GLSLANG_VALIDATOR_EXECUTABLE)
    message(FATAL_ERROR "glslangValidator not found (Debian: glslang-tools)")
  endif()
  set(outputs "")
  foreach(src IN LISTS S_SOURCES)
    get_filename_component(name "${src}" NAME)
    set(spv "${PROJECT_BINARY_DIR}/shaders/${name}.spv")
    add_custom_command(OUTPUT "${spv}"
      COMMAND "${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE}" -V --target-env vulkan1.2 --quiet
              -I"${PROJECT_SOURCE_DIR}/shaders" --depfile "${spv}.d" -o "${spv}" "${PROJECT_SOURCE_DIR}/shaders/${src}"
      DEPENDS "${PROJECT_SOURCE_DIR}/shaders/${src}"
      DEPFILE "${spv}.d"
      COMMENT "GLSL -> SPIR-V: ${src}")
    list(APPEND outputs "${spv}")
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
