# One library target per concept, built from the files of the chapter folder that teaches it and
# allowed to link only the concepts of earlier chapters (and vkt::base, from common/, chapter 00).
# A target's include directory is its own folder, so a chapter sees the headers of the chapters it
# links and no others. A test (tests/check_layering.cmake) reads the report written here and fails
# when a target reaches forward; another (tests/check_includes.cmake) does the same for #include.

set_property(GLOBAL PROPERTY VKT_LAYERING_LINES "")

# vkt_add_module(NAME CHAPTER <nn> SOURCES ... [DEPS module...] [LIBS other-targets...] [HOOK])
# HOOK: the module compiles against the test harness's hook header (harness/frame_harness.hpp;
# harness/ goes on the include path, and tests/check_includes.cmake keeps the harness's other
# headers, which count as chapter 05, out of chapters 03 and 04), and every program that links the
# module links the harness too (or, in the lesson-only build, its no-ops). The harness is no
# dependency of the lesson: it builds on chapter 05's memory to make its images, and the
# lesson-only build runs chapters 03-06 without it.
function(vkt_add_module name)
  cmake_parse_arguments(M "HOOK" "CHAPTER" "SOURCES;DEPS;LIBS" ${ARGN})
  add_library(vkt_${name} STATIC ${M_SOURCES})
  add_library(vkt::${name} ALIAS vkt_${name})
  target_include_directories(vkt_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  set(deps "")
  foreach(dep IN LISTS M_DEPS)
    list(APPEND deps vkt::${dep})
  endforeach()
  target_link_libraries(vkt_${name} PUBLIC ${deps} ${M_LIBS} PRIVATE vkt_warnings)
  if(M_HOOK)
    target_include_directories(vkt_${name} PUBLIC "${PROJECT_SOURCE_DIR}/harness")
    target_link_libraries(vkt_${name} INTERFACE vkt::harness)
    set_property(GLOBAL APPEND PROPERTY VKT_LAYERING_LINES "hook ${name}")
  endif()
  set_property(GLOBAL PROPERTY VKT_CHAPTER_OF_${name} ${M_CHAPTER})
  set_property(GLOBAL APPEND PROPERTY VKT_LAYERING_LINES "module ${name} ${M_CHAPTER} ${M_DEPS}")
endfunction()

# vkt_add_chapter(<nn_name> MODULES module... [SOURCES ...] [LIBS ...]): the chapter's program.
function(vkt_add_chapter dir)
  cmake_parse_arguments(C "" "" "SOURCES;MODULES;LIBS" ${ARGN})
  string(SUBSTRING "${dir}" 0 2 number)
  if(NOT number MATCHES "^[0-9][0-9]$")
    set(number 99) # a tool outside the chapters (bench/) may link every chapter
  endif()
  if(NOT C_SOURCES)
    set(C_SOURCES main.cpp)
  endif()
  add_executable(${dir} ${C_SOURCES})
  set(mods "")
  foreach(m IN LISTS C_MODULES)
    list(APPEND mods vkt::${m})
  endforeach()
  target_link_libraries(${dir} PRIVATE ${mods} ${C_LIBS} vkt_warnings)
  set_target_properties(${dir} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
  set_property(GLOBAL APPEND PROPERTY VKT_LAYERING_LINES "chapter ${dir} ${number} ${C_MODULES}")
endfunction()

function(vkt_write_layering_report)
  get_property(lines GLOBAL PROPERTY VKT_LAYERING_LINES)
  string(REPLACE ";" "\n" text "${lines}")
  # Chapter numbers of every module, so the check needs nothing but this file.
  set(chapters "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^module ([a-z_0-9]+) ([0-9]+)")
      string(APPEND chapters "chapter-of ${CMAKE_MATCH_1} ${CMAKE_MATCH_2}\n")
    endif()
  endforeach()
  file(WRITE "${PROJECT_BINARY_DIR}/layering.txt" "${chapters}${text}\n")
endfunction()
