cmake_minimum_required(VERSION 3.25)
project(vulkan_chapters VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VKT_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(VKT_BUILD_TESTS "Build the tests" ON)
option(VKT_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)
# Chapters 01-06 alone, with the test harness (harness/) replaced by no-ops: the proof that the
# lessons stand without it (tests/lesson_only.sh builds and runs it).
option(VKT_LESSON_ONLY "Build chapters 01-06 with the test harness replaced by no-ops" OFF)
if(VKT_LESSON_ONLY)
  set(VKT_BUILD_TESTS OFF)
  set(VKT_FUZZ OFF)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
find_package(Vulkan 1.3 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
# The project compiles the stb headers it uses itself (common/stb_image_write.cpp,
# chapters/08_textures/stb_image.cpp): the include folder only, not Debian's all-formats library.
add_library(vkt_stb_headers INTERFACE)
target_include_directories(vkt_stb_headers SYSTEM INTERFACE ${STB_INCLUDE_DIRS})

# Every target of the project compiles with these warnings.
add_library(vkt_warnings INTERFACE)
target_compile_options(vkt_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                               -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference
                                               -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
# Create-info structs are written with designated initializers naming only the fields that matter
# (design.md); the rest are zero by the language rules, which is what Vulkan wants.
target_compile_options(vkt_warnings INTERFACE -Wno-missing-field-initializers)
# GCC 12 reports std::string concatenation at -O3 as overlapping memcpy (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(vkt_warnings INTERFACE -Wno-restrict)
endif()
if(VKT_WERROR)
  target_compile_options(vkt_warnings INTERFACE -Werror)
endif()

include(VktLayering)
include(VktShaders)

if(VKT_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(shaders)
add_subdirectory(common)
add_subdirectory(chapters)
add_subdirectory(harness)
if(NOT VKT_LESSON_ONLY)
  add_subdirectory(bench)
  add_subdirectory(docs)
endif()

if(VKT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(VKT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

vkt_write_layering_report()

# The chapters find assets next to their build: <build>/assets, a copy of assets/.
# Chapters 10 and 11's knobs show what the committed accuracy data measured for each setting (knobs.cpp).
set(VKT_KNOB_DATA "${PROJECT_SOURCE_DIR}/bench/results/2026-12-25-h100")
add_custom_target(assets ALL COMMAND ${CMAKE_COMMAND} -E copy_directory "${PROJECT_SOURCE_DIR}/assets" "${PROJECT_BINARY_DIR}/assets"
                  COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/assets/accuracy"
                  COMMAND ${CMAKE_COMMAND} -E copy "${VKT_KNOB_DATA}/accuracy10/tone_map.csv"
                          "${VKT_KNOB_DATA}/accuracy10/pbr_msaa.csv"
                          "${VKT_KNOB_DATA}/accuracy10/quality_presets.csv" "${VKT_KNOB_DATA}/accuracy11/particle_integrators.csv"
                          "${PROJECT_BINARY_DIR}/assets/accuracy/"
                  COMMENT "Copying assets into the build tree")
