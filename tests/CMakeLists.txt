enable_language(C) # tools/enospc.c
find_package(GTest REQUIRED)
include(GoogleTest)

# Runtime folder for the window system (silences Mesa's XDG_RUNTIME_DIR warning); must be 0700.
set(VKT_TEST_RUNTIME_DIR "${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime")
file(MAKE_DIRECTORY "${VKT_TEST_RUNTIME_DIR}")
file(CHMOD "${VKT_TEST_RUNTIME_DIR}" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
set(VKT_TEST_OUT "${CMAKE_CURRENT_BINARY_DIR}/out")
file(MAKE_DIRECTORY "${VKT_TEST_OUT}")
set(VKT_XVFB_DIR "${CMAKE_CURRENT_BINARY_DIR}/xvfb")
# The tests expect lavapipe (its one queue family, its sample counts): pin the loader to it, so a
# machine with a GPU driver installed tests the same device as CI.
file(GLOB VKT_LAVAPIPE_ICD "/usr/share/vulkan/icd.d/lvp_icd.*.json")
if(NOT VKT_LAVAPIPE_ICD)
  message(FATAL_ERROR "lavapipe's driver manifest (/usr/share/vulkan/icd.d/lvp_icd.*.json) is missing: install mesa-vulkan-drivers")
endif()
list(GET VKT_LAVAPIPE_ICD 0 VKT_LAVAPIPE_ICD)

# vkt_test(NAME LABEL <label>... CMD <program args...> [EXIT n] [STDOUT_HAS re...] [STDERR_HAS re...]
#          [STDERR_LACKS re...] [STDERR_LINES_MAX n] [ENV NAME=VALUE...] [ABSENT file...] [WINDOWED] [ALLOW_VALIDATION])
# ABSENT: files the run must not leave behind (a failed run writes nothing half-done).
# WINDOWED tests run on the Xvfb fixture's display; the others have DISPLAY unset, so they are headless.
function(vkt_test name)
  cmake_parse_arguments(T "WINDOWED;ALLOW_VALIDATION" "EXIT;STDERR_LINES_MAX" "LABEL;CMD;STDOUT_HAS;STDERR_HAS;STDERR_LACKS;ENV;ABSENT" ${ARGN})
  set(args "")
  foreach(var CMD STDOUT_HAS STDERR_HAS STDERR_LACKS ENV ABSENT)
    if(T_${var})
      string(REPLACE ";" "|SEMI|" joined "${T_${var}}")
      list(APPEND args "-D${var}=${joined}")
    endif()
  endforeach()
  if(DEFINED T_EXIT)
    list(APPEND args "-DEXIT=${T_EXIT}")
  endif()
  if(DEFINED T_STDERR_LINES_MAX)
    list(APPEND args "-DSTDERR_LINES_MAX=${T_STDERR_LINES_MAX}")
  endif()
  if(T_ALLOW_VALIDATION)
    list(APPEND args "-DALLOW_VALIDATION=1")
  endif()
  if(T_WINDOWED)
    list(APPEND args "-DDISPLAY_FILE=${VKT_XVFB_DIR}/display")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${args} -P "${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake")
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABEL}" TIMEOUT 600
    ENVIRONMENT "XDG_RUNTIME_DIR=${VKT_TEST_RUNTIME_DIR};MESA_SHADER_CACHE_DISABLE=true;VK_DRIVER_FILES=${VKT_LAVAPIPE_ICD}"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
  if(T_WINDOWED)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb_display)
  endif()
endfunction()

# vkt_class("<class>" TEST...): the tests that hold one class of bad input or fault closed for good;
# docs/reliability.md's table of the classes is written from these labels (tools/reliability_classes.py).
function(vkt_class cls)
  set_property(TEST ${ARGN} APPEND PROPERTY LABELS "class:${cls}")
endfunction()

# A machine without a Vulkan driver: the loader is pointed at a driver manifest that does not exist.
set(VKT_NO_DRIVER_ENV "VK_DRIVER_FILES=${CMAKE_CURRENT_BINARY_DIR}/no-such-driver.json"
                      "VK_ICD_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-such-driver.json")

# ---- Xvfb fixture: one server on its own display for all windowed tests, stopped by PID ----
add_test(NAME xvfb_start COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/xvfb.sh" start "${VKT_XVFB_DIR}")
add_test(NAME xvfb_stop COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/xvfb.sh" stop "${VKT_XVFB_DIR}")
set_tests_properties(xvfb_start PROPERTIES FIXTURES_SETUP xvfb LABELS "xvfb")
set_tests_properties(xvfb_stop PROPERTIES FIXTURES_CLEANUP xvfb LABELS "xvfb")
find_program(VKT_XDPYINFO xdpyinfo)
if(VKT_XDPYINFO)
  vkt_test(xvfb_display_answers LABEL xvfb WINDOWED CMD ${VKT_XDPYINFO} STDOUT_HAS "dimensions: +1280x1024")
endif()

# ---- build structure ----
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DREPORT=${PROJECT_BINARY_DIR}/layering.txt
                                -P "${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake")
set_tests_properties(layering PROPERTIES LABELS "build")
# Proven able to fail on a report whose chapter 04 module lists the harness and whose chapter 04
# program links chapter 05's memory.
vkt_test(layering_can_fail LABEL build EXIT 1
         CMD ${CMAKE_COMMAND} -DREPORT=${CMAKE_CURRENT_SOURCE_DIR}/data/layering_bad_report.txt
             -P "${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake"
         STDERR_HAS "module render_pass links vkt::harness"
                    "04_render_pass .chapter 04. links vkt::memory")
# The same for #include, proven able to fail on a fixture tree whose chapter 01 includes chapter 02.
add_test(NAME layering_includes COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P "${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake")
vkt_test(layering_includes_can_fail LABEL build EXIT 1
         CMD ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/layering_bad -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake
         STDERR_HAS "chapters/01_first/first.cpp .chapter 01. includes later.hpp")
# Each call a chapter teaches is written in that chapter's folder and nowhere else.
add_test(NAME lesson_placement COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P "${CMAKE_CURRENT_SOURCE_DIR}/check_placement.cmake")
vkt_test(lesson_placement_can_fail LABEL build EXIT 1
         CMD ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/placement_bad -P ${CMAKE_CURRENT_SOURCE_DIR}/check_placement.cmake
         STDERR_HAS "vkCreateRenderPass2 appears in chapters/09_depth/depth.cpp")
set_tests_properties(layering_includes lesson_placement PROPERTIES LABELS "build")
# Debian's python3 runs the Python tools (with python3-numpy, python3-skimage, python3-matplotlib).
find_program(VKT_DEBIAN_PYTHON python3 HINTS /usr/bin NO_DEFAULT_PATH)
if(NOT VKT_DEBIAN_PYTHON)
  find_program(VKT_DEBIAN_PYTHON python3)
endif()
# No reach-forward: the public names a chapter folder declares that its own chapter never uses,
# each on tests/data/public_name_exceptions.txt with its reason, or the test fails; proven able to
# fail on a fixture whose chapter declares a name for a later one.
# Each test's PASS_REGULAR_EXPRESSION is one pattern: CTest passes a test on any pattern of the list,
# and a ';' inside a quoted pattern makes it two. Proven able to fail on a saved test list.
add_test(NAME pass_patterns COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/pass_patterns.py"
         "${CMAKE_CTEST_COMMAND}" "${PROJECT_BINARY_DIR}")
set_tests_properties(pass_patterns PROPERTIES LABELS "build")
vkt_test(pass_patterns_can_fail LABEL build EXIT 1
         CMD ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/pass_patterns.py" --json
             "${CMAKE_CURRENT_SOURCE_DIR}/data/pass_patterns_bad.json"
         STDOUT_HAS "FAIL split: PASS_REGULAR_EXPRESSION is 2 patterns" "3 tests, 1 with more than one pass pattern")
add_test(NAME public_names COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/public_names.py" "${PROJECT_SOURCE_DIR}")
vkt_test(public_names_can_fail LABEL build EXIT 1
         CMD ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/public_names.py" "${CMAKE_CURRENT_SOURCE_DIR}/data/public_names_bad"
         STDOUT_HAS "01_first:forALaterChapter: declared in chapters/01_first/first.hpp")
set_tests_properties(public_names PROPERTIES LABELS "build" PASS_REGULAR_EXPRESSION " 0 not excepted. 0 stale exceptions")
# Every printed name escaped: each operand a message prints (printf's strings, the text of an
# error, a warning or a note) is a literal, a number, or goes through vkt::printable or vkt::quote,
# or is on tests/data/printed_name_exceptions.txt with why it cannot hold what a user wrote; proven
# able to fail on a fixture that prints a path and a material name raw.
add_test(NAME printed_names COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/printed_names.py" "${PROJECT_SOURCE_DIR}")
set_tests_properties(printed_names PROPERTIES LABELS "build"
                     PASS_REGULAR_EXPRESSION " 0 not escaped and not excepted. 0 stale exceptions")
vkt_test(printed_names_can_fail LABEL build EXIT 1
         CMD ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/printed_names.py" "${CMAKE_CURRENT_SOURCE_DIR}/data/printed_names_bad"
             --exceptions "${CMAKE_CURRENT_SOURCE_DIR}/data/printed_names_bad/exceptions.txt"
         STDOUT_HAS "FAIL chapters/01_first/first.cpp:6: prints `path` unescaped"
                    "FAIL chapters/01_first/first.cpp:7: prints `material` unescaped"
                    "`oldName` is listed in exceptions.txt but printed nowhere" "FAIL exceptions.txt:3: expected FILE")
vkt_class("escaped names" printed_names printed_names_can_fail)
# docs/reliability.md's table of the classes closed for good is written from these labels (and the
# unit tests' suites): it must name what the tests hold now.
add_test(NAME reliability_classes_fresh COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/reliability_classes.py"
         "${PROJECT_BINARY_DIR}" --check "${PROJECT_SOURCE_DIR}/docs/data/reliability_classes.md")
set_tests_properties(reliability_classes_fresh PROPERTIES LABELS "docs" PASS_REGULAR_EXPRESSION "reliability classes fresh"
                     ENVIRONMENT "VKT_CTEST=${CMAKE_CTEST_COMMAND}")
# The learner's path against its budgets, measured by what a chapter's main.cpp includes: chapter
# 06's reading path (the include closure of its main.cpp, each header with its .cpp, minus the
# files tagged harness or support) at most 1,800 code lines and 2,400 lines, chapter 03's folder at
# most 520 and 700, no lesson file over 350 lines; a budget not met is on
# tests/data/path_budget_exceptions.txt with a ceiling that follows the code down, or the test
# fails, and so does a tagged file that makes a lesson call of chapters 01-06 (vkCmdDraw, ...).
# Proven able to fail on every rule of the list with a planted exceptions file and a file limit
# that some lesson file is always over, and on the closure and the tags with planted files: an
# include that brings chapter 10's renderer into chapter 06's path, a harness file that draws and
# a support file that looks a lesson call up by name.
add_test(NAME path_budget COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/path_budget.py" "${PROJECT_SOURCE_DIR}")
set_tests_properties(path_budget PROPERTIES LABELS "docs" PASS_REGULAR_EXPRESSION "\n0 budget failures")
vkt_test(path_budget_can_fail LABEL docs EXIT 1
         CMD ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/path_budget.py" "${PROJECT_SOURCE_DIR}" --file-limit 60
             --exceptions "${CMAKE_CURRENT_SOURCE_DIR}/data/path_budget_bad.txt"
         STDOUT_HAS "FAIL chapters/.*: [0-9]+ lines, over its budget of 60"
                    "FAIL 06_pipeline:path:code: [0-9]+ code lines, over its budget of 1800"
                    "FAIL 06_pipeline:path:lines: [0-9]+ lines, over the ceiling of 100 in path_budget_bad.txt"
                    "FAIL 03_swapchain:folder:code: [0-9]+ code lines; lower its ceiling of 99999"
                    "FAIL chapters/01_instance/check.hpp: [0-9]+ lines, within its budget of 60: remove it"
                    "FAIL chapters/01_instance/no_such_file.cpp: listed in path_budget_bad.txt but no such"
                    "FAIL path_budget_bad.txt:6: expected NAME CEILING REASON")
vkt_test(path_budget_planted_can_fail LABEL docs EXIT 1
         CMD ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/path_budget.py" "${PROJECT_SOURCE_DIR}"
             --plant "${CMAKE_CURRENT_SOURCE_DIR}/data/path_budget_planted"
         STDOUT_HAS "FAIL 06_pipeline:path:code: [0-9]+ code lines, over (the ceiling of [0-9]+ in path_budget_exceptions.txt|its budget of 1800)"
                    "FAIL 06_pipeline:path:lines: [0-9]+ lines, over (the ceiling of [0-9]+ in path_budget_exceptions.txt|its budget of 2400)"
                    "  [0-9]+ / +[0-9]+  chapters/10_pbr/renderer.hpp"
                    "skipped \\(harness\\): common/planted_harness.hpp" "skipped \\(support\\): common/planted_support.hpp"
                    "FAIL common/planted_harness.hpp:12: tagged harness, calls vkCmdDraw: a lesson call"
                    "FAIL common/planted_support.hpp:7: tagged support, looks up \"vkCmdBeginRenderingKHR\""
                    "FAIL chapters/05_shaders/planted_lesson.hpp: only tagged files include it")
# The committed .clang-format is applied to every C++ file and GLSL-shared header.
find_program(VKT_CLANG_FORMAT clang-format)
if(VKT_CLANG_FORMAT)
  file(GLOB_RECURSE VKT_FORMATTED CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/chapters/*.cpp" "${PROJECT_SOURCE_DIR}/chapters/*.hpp"
       "${PROJECT_SOURCE_DIR}/common/*.cpp" "${PROJECT_SOURCE_DIR}/common/*.hpp" "${PROJECT_SOURCE_DIR}/harness/*.cpp"
       "${PROJECT_SOURCE_DIR}/harness/*.hpp" "${PROJECT_SOURCE_DIR}/tests/*.cpp"
       "${PROJECT_SOURCE_DIR}/bench/*.cpp" "${PROJECT_SOURCE_DIR}/scripts/*.cpp" "${PROJECT_SOURCE_DIR}/shaders/*.h")
  list(FILTER VKT_FORMATTED EXCLUDE REGEX "/tests/data/")
  add_test(NAME clang_format COMMAND ${VKT_CLANG_FORMAT} --dry-run --Werror ${VKT_FORMATTED})
  set_tests_properties(clang_format PROPERTIES LABELS "build")
endif()

# ---- unit tests: no GPU needed ----
add_executable(unit_tests unit/test_options.cpp unit/test_device_scoring.cpp unit/test_memory.cpp unit/test_depth.cpp
                          unit/test_model.cpp
                          unit/test_lifetimes.cpp unit/test_swapchain.cpp unit/test_pbr.cpp unit/test_particles.cpp
                          unit/test_untrusted.cpp unit/test_image_files.cpp unit/test_limits.cpp unit/test_materials.cpp
                          unit/test_orbit.cpp)
target_link_libraries(unit_tests PRIVATE vkt::particles GTest::gtest_main vkt_warnings)
target_compile_definitions(unit_tests PRIVATE VKT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VKT_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(unit_tests spirv)
gtest_discover_tests(unit_tests PROPERTIES LABELS "unit")

# ---- chapter 01 ----
set(ch01 $<TARGET_FILE:01_instance>)
vkt_test(01_instance_strict LABEL 01_instance CMD ${ch01} --validation strict
         STDOUT_HAS "Vulkan loader: 1\\.[0-9]+\\.[0-9]+" "\\* VK_LAYER_KHRONOS_validation" "\\* VK_EXT_debug_utils"
                    "VK_EXT_validation_features .*from VK_LAYER_KHRONOS_validation" "synchronization validation")
vkt_test(01_instance_validation_off LABEL 01_instance CMD ${ch01} --validation off STDOUT_HAS "validation: off")
vkt_test(01_instance_demo_error_strict LABEL 01_instance EXIT 3 CMD ${ch01} --validation strict --demo-validation-error
         STDERR_HAS "\\[validation error\\].*messageSeverity-requiredbitmask" "validation reported 1 error")
# Teardown messages count: a leak reported during vkDestroyInstance reaches the messenger chained
# into vkCreateInstance (the only one still listening for errors) and makes strict exit 3.
vkt_test(01_instance_leak_strict LABEL 01_instance EXIT 3 CMD ${ch01} --validation strict --demo-leak
         STDERR_HAS "\\[validation error\\].*VUID-vkDestroyInstance-instance-00629" "validation reported 1 error")
# The loader's own messages (here: a layer named in VK_INSTANCE_LAYERS) are shown with their
# source but do not fail a strict run; the validation layer's still do (the tests above).
vkt_test(01_instance_loader_message_not_counted LABEL 01_instance CMD ${ch01} --validation strict
         ENV "VK_INSTANCE_LAYERS=VK_LAYER_no_such_layer"
         STDERR_HAS "\\[loader warning\\] env var 'VK_INSTANCE_LAYERS' defined" STDERR_LACKS "validation reported")
vkt_test(01_instance_demo_error_on LABEL 01_instance EXIT 0 CMD ${ch01} --validation on --demo-validation-error
         STDERR_HAS "messageSeverity-requiredbitmask" ALLOW_VALIDATION)
vkt_test(01_instance_no_driver LABEL 01_instance EXIT 1 CMD ${ch01} --validation strict ENV ${VKT_NO_DRIVER_ENV}
         STDERR_HAS "^01_instance: error: no Vulkan driver found" STDERR_LINES_MAX 1)
# A machine without the validation layer: the loader is pointed at an empty layer path.
vkt_test(01_instance_no_layer_on LABEL 01_instance CMD ${ch01} --validation on ENV "VK_LAYER_PATH=${CMAKE_CURRENT_BINARY_DIR}/no-layers"
         STDERR_HAS "^warning: the validation layer VK_LAYER_KHRONOS_validation is not installed" STDOUT_HAS "validation: off")
vkt_test(01_instance_no_layer_strict LABEL 01_instance EXIT 1 CMD ${ch01} --validation strict
         ENV "VK_LAYER_PATH=${CMAKE_CURRENT_BINARY_DIR}/no-layers"
         STDERR_HAS "^01_instance: error: the validation layer VK_LAYER_KHRONOS_validation is not installed.*strict needs it"
         STDERR_LINES_MAX 1)
vkt_test(01_instance_bad_flag LABEL 01_instance EXIT 2 CMD ${ch01} --frobnicate STDERR_HAS "unknown option '--frobnicate'" "usage: 01_instance")
vkt_test(01_instance_bad_validation LABEL 01_instance EXIT 2 CMD ${ch01} --validation loud STDERR_HAS "--validation expects off, on or strict")
vkt_test(01_instance_render_flag_refused LABEL 01_instance EXIT 2 CMD ${ch01} --frames 3 STDERR_HAS "unknown option '--frames'")
vkt_test(01_instance_help LABEL 01_instance CMD ${ch01} --help STDOUT_HAS "--demo-validation-error" "exit codes")

# ---- chapter 02 ----
set(ch02 $<TARGET_FILE:02_device>)
vkt_test(02_device_strict LABEL 02_device CMD ${ch02} --validation strict
         STDOUT_HAS "\\[0\\] llvmpipe" "type CPU" "family 0: [0-9]+ queue\\(s\\), graphics\\|compute\\|transfer"
                    "heap 0: " "type 0: heap 0, " "score [0-9]+:" "chosen: \\[[0-9]+\\] llvmpipe"
                    "queues: graphics family 0" "enabled features:.* synchronization2" "logical device created")
vkt_test(02_device_explicit_index LABEL 02_device CMD ${ch02} --validation strict --device 0 STDOUT_HAS "chosen: \\[0\\] .*\\(from --device\\)")
vkt_test(02_device_index_out_of_range LABEL 02_device EXIT 1 CMD ${ch02} --validation strict --device 99
         STDERR_HAS "--device 99: there are only [0-9]+ physical device" STDERR_LINES_MAX 1)
vkt_test(02_device_no_driver LABEL 02_device EXIT 1 CMD ${ch02} --validation strict ENV ${VKT_NO_DRIVER_ENV}
         STDERR_HAS "no Vulkan driver found" STDERR_LINES_MAX 1)
vkt_test(02_device_bad_index LABEL 02_device EXIT 2 CMD ${ch02} --device first STDERR_HAS "--device expects an integer")
vkt_test(02_device_missing_value LABEL 02_device EXIT 2 CMD ${ch02} --device STDERR_HAS "--device needs a value")

# ---- docs: the checks must be able to fail ----
add_test(NAME docs_missing_tag_fails COMMAND ${CMAKE_COMMAND}
         "-DCMD=$<TARGET_FILE:docsnip>|SEMI|--root|SEMI|${PROJECT_SOURCE_DIR}|SEMI|--check|SEMI|${CMAKE_CURRENT_SOURCE_DIR}/data/doc_with_missing_tag.md"
         -DEXIT=1 "-DSTDERR_HAS=doc_with_missing_tag.md:3: tag 'no-such-tag' not found in chapters/01_instance/check.hpp"
         -P "${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake")
add_test(NAME docs_stale_page_fails COMMAND ${CMAKE_COMMAND}
         "-DCMD=$<TARGET_FILE:docsnip>|SEMI|--root|SEMI|${PROJECT_SOURCE_DIR}|SEMI|--compare|SEMI|${CMAKE_CURRENT_SOURCE_DIR}/data/docs_stale|SEMI|${CMAKE_CURRENT_SOURCE_DIR}/data/docs_stale/src/stale.md"
         -DEXIT=1 "-DSTDERR_HAS=docs_stale/stale.md differs from a fresh rendering"
         -P "${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake")
set_tests_properties(docs_missing_tag_fails docs_stale_page_fails PROPERTIES LABELS "docs")

# ---- tools for the rendering chapters' tests ----
pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)
add_executable(imgcheck tools/imgcheck.cpp)
target_link_libraries(imgcheck PRIVATE PkgConfig::STB vkt_warnings)
add_executable(xshot tools/xshot.cpp)
target_link_libraries(xshot PRIVATE PkgConfig::STB PkgConfig::X11)

# vkt_render_test(NAME LABEL l CMD chapter args... CHECK imgcheck-args... [STDOUT_HAS ...])
# Runs the chapter headless under strict validation, then checks its image with imgcheck.
# ALWAYS_HEADLESS: a chapter without a window (05), which takes no --headless flag.
function(vkt_render_test name)
  cmake_parse_arguments(R "ALWAYS_HEADLESS" "LABEL" "CMD;CHECK;STDOUT_HAS" ${ARGN})
  string(REPLACE ";" "|SEMI|" check "$<TARGET_FILE:imgcheck>;${R_CHECK}")
  set(headless --headless)
  if(R_ALWAYS_HEADLESS)
    set(headless "")
  endif()
  vkt_test(${name} LABEL ${R_LABEL} CMD ${R_CMD} ${headless} --validation strict STDOUT_HAS ${R_STDOUT_HAS} "wrote ")
  set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "VKT_THEN=${check}")
endfunction()

# vkt_windowed_test(NAME LABEL l PROGRAM target SIZE WxH [ARGS ...] [STEERED script.sh "its last line"]):
# a run in a window as a person would do it (windowed.sh); STEERED: a script that steers the run
# with the pointer and the keyboard (orbit.sh: the orbit camera; overlay.sh: the overlay's key;
# knobs.sh, particle_knobs.sh: the knobs), which runs alone on the display, whose pointer and
# keyboard are one for all.
function(vkt_windowed_test name)
  cmake_parse_arguments(W "" "LABEL;PROGRAM;SIZE" "ARGS;STEERED" ${ARGN})
  set(script windowed.sh)
  set(ok "windowed run ok")
  if(W_STEERED)
    list(GET W_STEERED 0 script)
    list(GET W_STEERED 1 ok)
  endif()
  vkt_test(${name} LABEL "${W_LABEL};windowed" WINDOWED
           CMD "${CMAKE_CURRENT_SOURCE_DIR}/${script}" $<TARGET_FILE:${W_PROGRAM}> $<TARGET_FILE:xshot>
               $<TARGET_FILE:imgcheck> "${VKT_TEST_OUT}/${name}" ${W_SIZE} ${W_ARGS}
           STDOUT_HAS "${ok}")
  if(W_STEERED)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

# ---- chapter 03 ----
set(ch03 $<TARGET_FILE:03_swapchain>)
vkt_render_test(03_swapchain_clear_t0 LABEL 03_swapchain CMD ${ch03} --size 64x48 --dt 0 --output ${VKT_TEST_OUT}/03_t0.png
                CHECK clear ${VKT_TEST_OUT}/03_t0.png 0)
vkt_render_test(03_swapchain_clear_animated LABEL 03_swapchain
                CMD ${ch03} --size 97x61 --frames 7 --dt 0.37 --output ${VKT_TEST_OUT}/03_t6.png --timings ${VKT_TEST_OUT}/03_timings.json
                CHECK clear ${VKT_TEST_OUT}/03_t6.png 2.22 STDOUT_HAS "frames rendered: 7")
vkt_render_test(03_swapchain_output_float LABEL 03_swapchain CMD ${ch03} --size 40x30 --frames 4 --dt 0.5
                --output-float ${VKT_TEST_OUT}/03_t15.pfm CHECK clearpfm ${VKT_TEST_OUT}/03_t15.pfm 1.5)
vkt_test(03_swapchain_timings_json LABEL 03_swapchain CMD ${ch03} --headless --validation strict --frames 12 --dt 0.01
         --size 32x32 --timings ${VKT_TEST_OUT}/03_timings_b.json STDOUT_HAS "wrote .*03_timings_b.json")
# Warm-up frames at or above the frames rendered leave nothing to time: a bad command line, not a
# timings file of 0 samples and a median of 0.
vkt_test(03_swapchain_warmup_at_frames LABEL 03_swapchain EXIT 2 CMD ${ch03} --headless --frames 3 --warmup 3
         --timings ${VKT_TEST_OUT}/03_warmup_all.json STDERR_HAS "--warmup 3 leaves no frame to time: it must be less than --frames 3"
         ABSENT ${VKT_TEST_OUT}/03_warmup_all.json)
vkt_test(03_swapchain_warmup_headless_default LABEL 03_swapchain EXIT 2 CMD ${ch03} --headless --warmup 1
         --timings ${VKT_TEST_OUT}/03_warmup_one.json
         STDERR_HAS "--warmup 1 leaves no frame to time: a headless run renders 1 frame unless --frames says more"
         ABSENT ${VKT_TEST_OUT}/03_warmup_one.json)
set_property(TEST 03_swapchain_timings_json APPEND PROPERTY ENVIRONMENT
             "VKT_THEN=${CMAKE_COMMAND}|SEMI|-DFILE=${VKT_TEST_OUT}/03_timings_b.json|SEMI|-P|SEMI|${CMAKE_CURRENT_SOURCE_DIR}/check_timings.cmake")
vkt_windowed_test(03_swapchain_windowed LABEL 03_swapchain PROGRAM 03_swapchain SIZE 320x240)
vkt_test(03_swapchain_bad_present_mode LABEL 03_swapchain EXIT 2 CMD ${ch03} --present-mode vsync
         STDERR_HAS "--present-mode expects fifo, mailbox or immediate")
vkt_test(03_swapchain_bad_size LABEL 03_swapchain EXIT 2 CMD ${ch03} --size 0x10 STDERR_HAS "--size expects WxH")
vkt_test(03_swapchain_unwritable_output LABEL 03_swapchain EXIT 1 CMD ${ch03} --headless --validation strict
         --output /nonexistent-dir/x.png STDERR_HAS "cannot write /nonexistent-dir/x.png" STDERR_LINES_MAX 1 ABSENT /nonexistent-dir/x.png)

# ---- chapter 04 ----
set(ch04 $<TARGET_FILE:04_render_pass>)
vkt_render_test(04_render_pass_clear_t0 LABEL 04_render_pass CMD ${ch04} --size 64x48 --dt 0 --output ${VKT_TEST_OUT}/04_t0.png
                CHECK clear ${VKT_TEST_OUT}/04_t0.png 0)
vkt_render_test(04_render_pass_clear_animated LABEL 04_render_pass
                CMD ${ch04} --size 80x50 --frames 5 --dt 1.3 --output ${VKT_TEST_OUT}/04_t4.png
                CHECK clear ${VKT_TEST_OUT}/04_t4.png 5.2)
vkt_windowed_test(04_render_pass_windowed LABEL 04_render_pass PROGRAM 04_render_pass SIZE 320x240)
# Dynamic rendering clears to the same image as the render pass, headless and in a window.
vkt_render_test(04_render_pass_dynamic LABEL 04_render_pass
                CMD ${ch04} --size 80x50 --frames 5 --dt 1.3 --dynamic-rendering --output ${VKT_TEST_OUT}/04_dynamic.png
                CHECK clear ${VKT_TEST_OUT}/04_dynamic.png 5.2)
vkt_test(04_render_pass_dynamic_equals_pass LABEL 04_render_pass CMD $<TARGET_FILE:imgcheck> compare
         ${VKT_TEST_OUT}/04_t4.png ${VKT_TEST_OUT}/04_dynamic.png 0 0)
set_tests_properties(04_render_pass_dynamic_equals_pass PROPERTIES DEPENDS "04_render_pass_clear_animated;04_render_pass_dynamic")
vkt_windowed_test(04_render_pass_dynamic_windowed LABEL 04_render_pass PROGRAM 04_render_pass SIZE 320x240
                  ARGS --dynamic-rendering)

# ---- chapter 05 ----
set(ch05 $<TARGET_FILE:05_shaders>)
foreach(p IN ITEMS "checker;0;16" "rings;1;20" "gradient;2;16")
  list(GET p 0 pname)
  list(GET p 1 pindex)
  list(GET p 2 cell)
  vkt_render_test(05_shaders_${pname} LABEL 05_shaders ALWAYS_HEADLESS
                  CMD ${ch05} --pattern ${pname} --cell ${cell} --size 100x75 --output ${VKT_TEST_OUT}/05_${pname}.png
                  CHECK pattern ${VKT_TEST_OUT}/05_${pname}.png ${pindex} ${cell})
endforeach()
vkt_test(05_shaders_bad_pattern LABEL 05_shaders EXIT 2 CMD ${ch05} --pattern stripes STDERR_HAS "--pattern expects")
# Chapter 05 has no frame loop: it rejects the rendering flags it would ignore, and without
# --output it writes nothing (into the working directory or anywhere else).
foreach(flag "--frames;2" "--timings;${VKT_TEST_OUT}/05.json" "--output-float;${VKT_TEST_OUT}/05.pfm" "--headless" "--dt;0.1"
             "--present-mode;fifo")
  list(GET flag 0 fname)
  string(REPLACE "--" "" fid "${fname}")
  vkt_test(05_shaders_rejects_${fid} LABEL 05_shaders EXIT 2 CMD ${ch05} ${flag} STDERR_HAS "unknown option '${fname}'")
endforeach()
vkt_test(05_shaders_no_output_writes_nothing LABEL 05_shaders CMD ${ch05} --validation strict
         STDOUT_HAS "no --output given" ABSENT "${CMAKE_CURRENT_BINARY_DIR}/05_shaders.png")

# Bad SPIR-V: made from the real shader by a setup fixture, one directory per case.
set(VKT_BAD_SPV "${CMAKE_CURRENT_BINARY_DIR}/bad-spv")
add_test(NAME bad_spv_make COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/make_bad_spv.sh" "${PROJECT_BINARY_DIR}/shaders/pattern.comp.spv"
                                   "${VKT_BAD_SPV}/pattern" pattern.comp.spv)
set_tests_properties(bad_spv_make PROPERTIES FIXTURES_SETUP bad_spv LABELS "05_shaders")
foreach(c IN ITEMS "missing;no such file" "empty;the file is empty" "odd-size;size 5 bytes is not a multiple of 4"
                   "wrong-magic;not SPIR-V \\(magic number 0x73696874, expected 0x07230203\\)"
                   "short-header;12 bytes is shorter than the 20-byte SPIR-V header" "truncated;truncated \\(the instruction at word"
                   "fifo;it is a FIFO, not a regular file" "folder;it is a folder, not a file")
  list(GET c 0 case)
  list(GET c 1 message)
  vkt_test(05_shaders_spv_${case} LABEL 05_shaders EXIT 1 CMD ${ch05} --validation strict --shader-dir ${VKT_BAD_SPV}/pattern/${case}
           --output ${VKT_TEST_OUT}/05_bad_${case}.png
           STDERR_HAS "^05_shaders: error: shader .*/${case}/pattern.comp.spv: ${message}" STDERR_LINES_MAX 1
           ABSENT ${VKT_TEST_OUT}/05_bad_${case}.png)
  set_tests_properties(05_shaders_spv_${case} PROPERTIES FIXTURES_REQUIRED bad_spv)
endforeach()

# ---- chapter 06 ----
set(ch06 $<TARGET_FILE:06_pipeline>)
set(VKT_CACHE_ENV "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cache")
vkt_render_test(06_pipeline_triangle LABEL 06_pipeline CMD ${ch06} --size 320x240 --output ${VKT_TEST_OUT}/06_1x.png
                CHECK triangle ${VKT_TEST_OUT}/06_1x.png)
vkt_render_test(06_pipeline_triangle_odd_size LABEL 06_pipeline CMD ${ch06} --size 201x157 --output ${VKT_TEST_OUT}/06_odd.png
                CHECK triangle ${VKT_TEST_OUT}/06_odd.png)
vkt_windowed_test(06_pipeline_windowed LABEL 06_pipeline PROGRAM 06_pipeline SIZE 320x240)
# Dynamic rendering (chapter 04's PassTarget) draws the same images as the render pass, bit for bit,
# in chapters 06-10: with chapter 09's depth attachment, and with chapter 10's MSAA resolve.
# vkt_dynamic_equals(NAME LABEL REFERENCE_TEST REFERENCE.png PROGRAM ARGS...)
function(vkt_dynamic_equals name label reference_test reference)
  vkt_render_test(${name} LABEL ${label} CMD ${ARGN} --dynamic-rendering --output ${VKT_TEST_OUT}/${name}.png
                  CHECK compare ${VKT_TEST_OUT}/${reference} ${VKT_TEST_OUT}/${name}.png 0 0)
  set_tests_properties(${name} PROPERTIES DEPENDS ${reference_test})
endfunction()
vkt_dynamic_equals(06_pipeline_dynamic 06_pipeline 06_pipeline_triangle 06_1x.png ${ch06} --size 320x240)
vkt_windowed_test(06_pipeline_dynamic_windowed LABEL 06_pipeline PROGRAM 06_pipeline SIZE 320x240
                  ARGS --dynamic-rendering)

# The pipeline cache is chapter 07's.
# A relative XDG_CACHE_HOME is ignored, as the XDG specification says: the cache goes under
# $HOME/.cache, and no folder is made where the program runs (the test's working folder).
vkt_test(07_buffers_cache_relative_xdg LABEL 07_buffers CMD $<TARGET_FILE:07_buffers> --headless --validation strict --size 16x16
         ENV "XDG_CACHE_HOME=relative-cache" "HOME=${CMAKE_CURRENT_BINARY_DIR}/home-for-relative-xdg"
         STDOUT_HAS "pipeline cache ${CMAKE_CURRENT_BINARY_DIR}/home-for-relative-xdg/.cache/vulkan-chapters/"
         ABSENT "${CMAKE_CURRENT_BINARY_DIR}/relative-cache")
# The pipeline cache: a corrupt file and a foreign one are ignored with a warning; a good one is used.
add_test(NAME 07_buffers_cache_files COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/pipeline_cache.sh" $<TARGET_FILE:07_buffers> "${CMAKE_CURRENT_BINARY_DIR}/cache-test")
set_tests_properties(07_buffers_cache_files PROPERTIES LABELS 07_buffers ENVIRONMENT "XDG_RUNTIME_DIR=${VKT_TEST_RUNTIME_DIR}"
                     ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

make_directory("${VKT_BAD_SPV}")
add_test(NAME bad_spv_make_triangle COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/make_bad_spv.sh" "${PROJECT_BINARY_DIR}/shaders/triangle.vert.spv"
                                   "${VKT_BAD_SPV}/triangle" triangle.vert.spv)
set_tests_properties(bad_spv_make_triangle PROPERTIES FIXTURES_SETUP bad_spv_triangle LABELS "06_pipeline")
foreach(c IN ITEMS "missing;no such file" "empty;the file is empty" "odd-size;size 5 bytes is not a multiple of 4"
                   "wrong-magic;not SPIR-V" "short-header;12 bytes is shorter than the 20-byte SPIR-V header" "truncated;truncated")
  list(GET c 0 case)
  list(GET c 1 message)
  vkt_test(06_pipeline_spv_${case} LABEL 06_pipeline EXIT 1 CMD ${ch06} --headless --validation strict
           --shader-dir ${VKT_BAD_SPV}/triangle/${case}
           STDERR_HAS "^06_pipeline: error: shader .*/${case}/triangle.vert.spv: ${message}" STDERR_LINES_MAX 1)
  set_tests_properties(06_pipeline_spv_${case} PROPERTIES FIXTURES_REQUIRED bad_spv_triangle)
endforeach()

# SPIR-V that passes the header checks but is still wrong: each is caught before the driver sees it.
add_test(NAME bad_shaders_make COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/make_bad_shaders.sh" "${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE}"
                                       "${PROJECT_BINARY_DIR}/shaders" "${VKT_BAD_SPV}/semantic")
set_tests_properties(bad_shaders_make PROPERTIES FIXTURES_SETUP bad_shaders LABELS "06_pipeline")
foreach(c IN ITEMS "wrong-stage;triangle.vert.spv: no entry point 'main' for the vertex stage \\(it has: fragment 'main'\\)"
                   "not-main;triangle.vert.spv: no entry point 'main' for the vertex stage \\(it has: vertex 'mian'\\)"
                   "id-bound;triangle.vert.spv: invalid SPIR-V: .*id bound"
                   "random-operands;triangle.vert.spv: invalid SPIR-V: "
                   "vertex-interface;triangle.vert.spv: the vertex shader reads location [0-3], which the pipeline's vertex input does not provide"
                   "fragment-interface;triangle.frag.spv: the fragment shader writes location 1, but the render pass has one colour attachment")
  list(GET c 0 case)
  list(GET c 1 message)
  vkt_test(06_pipeline_shader_${case} LABEL 06_pipeline EXIT 1 CMD ${ch06} --headless --validation strict
           --shader-dir ${VKT_BAD_SPV}/semantic/${case} STDERR_HAS "^06_pipeline: error: shader .*/${case}/${message}" STDERR_LINES_MAX 1)
  set_tests_properties(06_pipeline_shader_${case} PROPERTIES FIXTURES_REQUIRED bad_shaders)
endforeach()

# ---- chapter 07 ----
set(ch07 $<TARGET_FILE:07_buffers>)
foreach(f IN ITEMS "0;0;1" "3;1.5;1" "6;3;0.8" "9;4.5;1")
  list(GET f 0 frameIndex)
  list(GET f 1 seconds)
  list(GET f 2 exposure)
  math(EXPR frames "${frameIndex} + 1")
  vkt_render_test(07_buffers_cube_t${frameIndex} LABEL 07_buffers
                  CMD ${ch07} --size 320x240 --frames ${frames} --dt 0.5 --exposure ${exposure} --output ${VKT_TEST_OUT}/07_t${frameIndex}.png
                  CHECK cube ${VKT_TEST_OUT}/07_t${frameIndex}.png ${seconds} ${exposure} STDOUT_HAS "uploaded 24 vertices and 36 indices")
endforeach()
vkt_render_test(07_buffers_cube_wide LABEL 07_buffers CMD ${ch07} --size 400x150 --frames 2 --dt 0.7 --output ${VKT_TEST_OUT}/07_wide.png
                CHECK cube ${VKT_TEST_OUT}/07_wide.png 0.7 1)
vkt_windowed_test(07_buffers_windowed LABEL 07_buffers PROGRAM 07_buffers SIZE 320x240)
vkt_dynamic_equals(07_buffers_dynamic 07_buffers 07_buffers_cube_wide 07_wide.png ${ch07} --size 400x150 --frames 2
                   --dt 0.7)
vkt_test(07_buffers_bad_exposure LABEL 07_buffers EXIT 2 CMD ${ch07} --exposure bright STDERR_HAS "--exposure expects")

# ---- chapter 08 ----
set(ch08 $<TARGET_FILE:08_textures>)
set(VKT_TILES "${PROJECT_SOURCE_DIR}/assets/textures/tiles.png")
vkt_render_test(08_textures_one_to_one LABEL 08_textures
                CMD ${ch08} --view flat --filter nearest --no-mipmaps --output ${VKT_TEST_OUT}/08_flat.png
                CHECK compare ${VKT_TEST_OUT}/08_flat.png ${VKT_TILES} 1 0)
vkt_render_test(08_textures_one_to_one_user_image LABEL 08_textures
                CMD ${ch08} --view flat --filter nearest --no-mipmaps --texture ${CMAKE_CURRENT_SOURCE_DIR}/data/odd_size.png
                    --output ${VKT_TEST_OUT}/08_flat_odd.png
                CHECK compare ${VKT_TEST_OUT}/08_flat_odd.png ${CMAKE_CURRENT_SOURCE_DIR}/data/odd_size.png 1 0 STDOUT_HAS "97x61")
# A BMP stored top row first (a negative height), which stb_image's header reader gives as
# negative: it was refused as having no pixels.
vkt_render_test(08_textures_one_to_one_top_down_bmp LABEL 08_textures
                CMD ${ch08} --view flat --filter nearest --no-mipmaps --texture ${CMAKE_CURRENT_SOURCE_DIR}/data/top_down.bmp
                    --output ${VKT_TEST_OUT}/08_flat_top_down.png
                CHECK compare ${VKT_TEST_OUT}/08_flat_top_down.png ${CMAKE_CURRENT_SOURCE_DIR}/data/top_down.bmp 1 0 STDOUT_HAS "24x16")
file(MAKE_DIRECTORY "${VKT_TEST_OUT}/08_mips")
vkt_render_test(08_textures_mip_chain LABEL 08_textures CMD ${ch08} --size 64x64 --dump-mips ${VKT_TEST_OUT}/08_mips
                    --output ${VKT_TEST_OUT}/08_mips.png
                CHECK mips ${VKT_TEST_OUT}/08_mips 9 STDOUT_HAS "9 mip level")
vkt_test(08_textures_grazing_isotropic LABEL 08_textures CMD ${ch08} --headless --validation strict --anisotropy 1
         --output ${VKT_TEST_OUT}/08_grazing_a1.png STDOUT_HAS "anisotropy 1")
vkt_render_test(08_textures_anisotropy_changes_grazing LABEL 08_textures CMD ${ch08} --anisotropy 16 --output ${VKT_TEST_OUT}/08_grazing_a16.png
                CHECK differ ${VKT_TEST_OUT}/08_grazing_a1.png ${VKT_TEST_OUT}/08_grazing_a16.png 4 0.02 STDOUT_HAS "anisotropy 16")
set_tests_properties(08_textures_anisotropy_changes_grazing PROPERTIES DEPENDS 08_textures_grazing_isotropic)
vkt_render_test(08_textures_mipmaps_change_grazing LABEL 08_textures CMD ${ch08} --anisotropy 1 --no-mipmaps --output ${VKT_TEST_OUT}/08_grazing_nomips.png
                CHECK differ ${VKT_TEST_OUT}/08_grazing_a1.png ${VKT_TEST_OUT}/08_grazing_nomips.png 4 0.02 STDOUT_HAS "1 mip level")
set_tests_properties(08_textures_mipmaps_change_grazing PROPERTIES DEPENDS 08_textures_grazing_isotropic)
vkt_windowed_test(08_textures_windowed LABEL 08_textures PROGRAM 08_textures SIZE 320x240)
vkt_dynamic_equals(08_textures_dynamic 08_textures 08_textures_one_to_one 08_flat.png ${ch08} --view flat --filter nearest
                   --no-mipmaps)
foreach(c IN ITEMS "missing.png;no such file" "empty.png;the file is empty" "truncated.png;the file is truncated or corrupt"
                   "not_an_image.png;not an image in a format stb_image reads" "zero_size.png;it has no pixels"
                   "huge_declared.bmp;1x16711681 pixels is more than the chapters load"
                   "truncated_rle.hdr;not an image in a format stb_image reads here"
                   "short_16bit.pgm;not an image in a format stb_image reads here"
                   # stb_image reads a TGA or a BMP past its end as zeros: half a file was a black half.
                   "half.tga;the file is truncated: its header declares 64x64 pixels of 24 bits, which needs 12306 bytes"
                   "half_runs.tga;the file is truncated: its header declares 64x64 pixels of 24 bits in runs, and the file"
                   "half_rows.bmp;the file is truncated: its header declares 64x64 pixels of 24 bits, which needs 12342 bytes"
                   # A JPEG Huffman table of 1612 codes: stb_image 2.27 wrote past its arrays (fuzz_tga found it).
                   "dht_overflow.jpg;the file is corrupt: a Huffman table \\(DHT, at byte 17\\) of 1612 codes; JPEG allows 256")
  list(GET c 0 file)
  list(GET c 1 message)
  string(REGEX REPLACE "\\.[a-z]+$" "" case "${file}")
  # Decoding is bounded: each of these ends within seconds (the .hdr once looped forever, the .bmp
  # took a minute and the .pgm read past its buffer).
  vkt_test(08_textures_bad_${case} LABEL 08_textures EXIT 1 CMD ${ch08} --headless --validation strict --output ${VKT_TEST_OUT}/08_bad_${case}.png
           --texture ${CMAKE_CURRENT_SOURCE_DIR}/data/${file}
           STDERR_HAS "^08_textures: error: image .*/${file}: ${message}" STDERR_LINES_MAX 1 ABSENT ${VKT_TEST_OUT}/08_bad_${case}.png)
  set_tests_properties(08_textures_bad_${case} PROPERTIES TIMEOUT 30)
endforeach()
vkt_class("truncated and corrupt images" 08_textures_bad_truncated 08_textures_bad_half 08_textures_bad_half_runs
          08_textures_bad_half_rows 08_textures_bad_dht_overflow 08_textures_one_to_one_top_down_bmp)
vkt_test(08_textures_bad_filter LABEL 08_textures EXIT 2 CMD ${ch08} --filter cubic STDERR_HAS "--filter expects nearest or linear")
vkt_test(08_textures_bad_view LABEL 08_textures EXIT 2 CMD ${ch08} --view sideways STDERR_HAS "--view expects flat or grazing")

# ---- chapter 09 ----
set(ch09 $<TARGET_FILE:09_depth>)
foreach(mode IN ITEMS "standard" "reverse" "reverse_infinite")
  set(flags "")
  if(mode STREQUAL "reverse")
    set(flags --reverse-z)
  elseif(mode STREQUAL "reverse_infinite")
    set(flags --reverse-z --infinite-far)
  endif()
  foreach(demo IN ITEMS "overlap;A" "overlap-swapped;B")
    list(GET demo 0 name)
    list(GET demo 1 nearer)
    vkt_render_test(09_depth_${name}_${mode} LABEL 09_depth CMD ${ch09} --size 320x240 ${flags} --demo ${name}
                    --output ${VKT_TEST_OUT}/09_${name}_${mode}.png CHECK overlap ${VKT_TEST_OUT}/09_${name}_${mode}.png ${nearer})
  endforeach()
endforeach()
vkt_test(09_depth_sweep LABEL 09_depth CMD $<TARGET_FILE:depth_sweep> --validation strict --csv ${VKT_TEST_OUT}/09_sweep.csv
         STDOUT_HAS "standard D32_SFLOAT +z = 1000 " "reverse  D32_SFLOAT +z = 1000 " "standard D16_UNORM +z = 1000 " "wrote .*09_sweep.csv")
set_property(TEST 09_depth_sweep APPEND PROPERTY ENVIRONMENT "VKT_THEN=$<TARGET_FILE:imgcheck>|SEMI|sweep|SEMI|${VKT_TEST_OUT}/09_sweep.csv|SEMI|1000|SEMI|100")
vkt_render_test(09_depth_model LABEL 09_depth CMD ${ch09} --size 320x240 --frames 3 --dt 0.4 --output ${VKT_TEST_OUT}/09_torus.png
                CHECK coverage ${VKT_TEST_OUT}/09_torus.png 0.1 STDOUT_HAS "model: 561 vertices .* 1024 triangles, 1 group\\(s\\), 1 material")
vkt_render_test(09_depth_model_reverse_z LABEL 09_depth CMD ${ch09} --size 320x240 --reverse-z --infinite-far --output ${VKT_TEST_OUT}/09_torus_rz.png
                CHECK compare ${VKT_TEST_OUT}/09_torus_rz.png ${VKT_TEST_OUT}/09_torus_t0.png 2 0.002)
vkt_test(09_depth_model_t0 LABEL 09_depth CMD ${ch09} --headless --validation strict --size 320x240 --output ${VKT_TEST_OUT}/09_torus_t0.png)
# --depth-format: each fixed-point format runs clean and says which it got; a bad name is a usage error.
foreach(f d16 d24 d32)
  vkt_test(09_depth_format_${f} LABEL 09_depth CMD ${ch09} --headless --validation strict --size 160x120 --depth-format ${f}
           STDOUT_HAS "depth format D[0-9]+_")
endforeach()
vkt_test(09_depth_bad_format LABEL 09_depth EXIT 2 CMD ${ch09} --depth-format d8 STDERR_HAS "--depth-format expects d32, d24 or d16, got 'd8'")
set_tests_properties(09_depth_model_reverse_z PROPERTIES DEPENDS 09_depth_model_t0)
vkt_render_test(09_depth_user_texture LABEL 09_depth CMD ${ch09} --size 320x240 --texture ${CMAKE_CURRENT_SOURCE_DIR}/data/odd_size.png
                --output ${VKT_TEST_OUT}/09_torus_odd.png CHECK differ ${VKT_TEST_OUT}/09_torus_odd.png ${VKT_TEST_OUT}/09_torus_t0.png 8 0.05)
set_tests_properties(09_depth_user_texture PROPERTIES DEPENDS 09_depth_model_t0)
# A real-world OBJ: Debian's assimp-testmodels spider, 19 groups, 5 materials, textures named with
# Windows paths (".\\tex.jpg").
set(VKT_SPIDER /usr/share/assimp/models/OBJ/spider.obj)
vkt_render_test(09_depth_real_world_obj LABEL 09_depth CMD ${ch09} --size 320x240 --model ${VKT_SPIDER} --output ${VKT_TEST_OUT}/09_spider.png
                CHECK coverage ${VKT_TEST_OUT}/09_spider.png 0.05 STDOUT_HAS "19 group\\(s\\), 5 material\\(s\\)")
set_property(TEST 09_depth_real_world_obj APPEND PROPERTY ENVIRONMENT "VKT_FORBID_STDERR=warning: material")
vkt_windowed_test(09_depth_windowed LABEL 09_depth PROGRAM 09_depth SIZE 320x240)
vkt_windowed_test(09_depth_orbit LABEL 09_depth PROGRAM 09_depth SIZE 320x240 STEERED orbit.sh "orbit camera ok")
# --camera-orbit's values: each outside its range is a bad command line naming the ranges.
foreach(bad "0,90,1" "0,-89.5,1" "361,0,1" "0,0,0" "0,0,100" "0,0" "0,0,1,2" "0,nan,1" "a,b,c")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  vkt_test(09_depth_camera_orbit_bad_${id} LABEL 09_depth EXIT 2 CMD ${ch09} --headless --camera-orbit "${bad}"
           --output ${VKT_TEST_OUT}/09_orbit_bad.png
           STDERR_HAS "--camera-orbit expects YAW,PITCH,DISTANCE with yaw in \\[-360, 360\\], pitch in \\[-89, 89\\]"
           ABSENT ${VKT_TEST_OUT}/09_orbit_bad.png)
endforeach()
vkt_test(09_depth_camera_orbit_demo LABEL 09_depth EXIT 2 CMD ${ch09} --headless --demo overlap --camera-orbit 0,0,1
         STDERR_HAS "--camera-orbit orbits the model, and --demo draws quads fixed to the screen")
vkt_dynamic_equals(09_depth_dynamic 09_depth 09_depth_model 09_torus.png ${ch09} --size 320x240 --frames 3 --dt 0.4)
# A depth format with stencil (where offered): the stencil attachment gets the description's own
# operations, and the image is still the render pass's.
vkt_render_test(09_depth_model_d24 LABEL 09_depth CMD ${ch09} --size 320x240 --frames 3 --dt 0.4 --depth-format d24
                --output ${VKT_TEST_OUT}/09_torus_d24.png CHECK coverage ${VKT_TEST_OUT}/09_torus_d24.png 0.1)
vkt_dynamic_equals(09_depth_dynamic_d24 09_depth 09_depth_model_d24 09_torus_d24.png ${ch09} --size 320x240 --frames 3
                   --dt 0.4 --depth-format d24)
vkt_windowed_test(09_depth_dynamic_windowed LABEL 09_depth PROGRAM 09_depth SIZE 320x240 ARGS --dynamic-rendering)
# One polygon of 5000 corners (generated here): triangulating it would take seconds to minutes.
set(VKT_HUGE_POLYGON "${CMAKE_CURRENT_BINARY_DIR}/huge_polygon.obj")
if(NOT EXISTS "${VKT_HUGE_POLYGON}")
  set(text "")
  set(face "f")
  foreach(k RANGE 1 5000)
    string(APPEND text "v ${k} 0 0\n")
    string(APPEND face " ${k}")
  endforeach()
  file(WRITE "${VKT_HUGE_POLYGON}" "${text}${face}\n")
endif()
vkt_test(09_depth_bad_huge_polygon LABEL 09_depth EXIT 1 CMD ${ch09} --headless --validation strict --model ${VKT_HUGE_POLYGON}
         STDERR_HAS "^09_depth: error: model .*huge_polygon.obj:5001: a face with 5000 corners; at most 4096" STDERR_LINES_MAX 1)
set_tests_properties(09_depth_bad_huge_polygon PROPERTIES TIMEOUT 30)
foreach(c IN ITEMS "missing.obj;no such file" "empty.obj;the file is empty" "corrupt.obj:2;'a' is not a vertex reference"
                   "no_faces.obj;it has no faces" "out_of_range.obj;a face refers to vertex 7, but the file has 3"
                   "nan_value.obj:3;nan is not a finite 32-bit float" "inf_value.obj:3;inf is not a finite 32-bit float"
                   "huge_value.obj:2;1e39 is not a finite 32-bit float"
                   "huge_index.obj:4;the index 12345678901234567890 does not fit a 32-bit integer"
                   "mtllib_device.obj:1;mtllib /dev/zero is not a regular file"
                   "negative_kd.obj;material \"neg\": Kd\\[0\\] -5 is outside \\[0, 1\\]")
  list(GET c 0 where) # file or file:line
  list(GET c 1 message)
  string(REGEX REPLACE ":[0-9]+$" "" file "${where}")
  string(REPLACE ".obj" "" case "${file}")
  vkt_test(09_depth_bad_${case} LABEL 09_depth EXIT 1 CMD ${ch09} --headless --validation strict --output ${VKT_TEST_OUT}/09_bad_${case}.png
           --model ${CMAKE_CURRENT_SOURCE_DIR}/data/${file}
           STDERR_HAS "^09_depth: error: model .*/${where}: ${message}" STDERR_LINES_MAX 1 ABSENT ${VKT_TEST_OUT}/09_bad_${case}.png)
endforeach()
vkt_class("material values" 09_depth_bad_negative_kd)
vkt_test(09_depth_bad_texture LABEL 09_depth EXIT 1 CMD ${ch09} --headless --validation strict --texture ${CMAKE_CURRENT_SOURCE_DIR}/data/truncated.png
         STDERR_HAS "image .*truncated.png: the file is truncated or corrupt" STDERR_LINES_MAX 1)
vkt_test(09_depth_infinite_without_reverse LABEL 09_depth EXIT 2 CMD ${ch09} --infinite-far STDERR_HAS "--infinite-far needs --reverse-z")
vkt_test(09_depth_bad_demo LABEL 09_depth EXIT 2 CMD ${ch09} --demo stack STDERR_HAS "--demo expects overlap or overlap-swapped")
vkt_windowed_test(03_swapchain_windowed_mailbox LABEL 03_swapchain PROGRAM 03_swapchain SIZE 320x240 ARGS --present-mode mailbox)
# The lessons without the test harness: chapters 01-06 built with VKT_LESSON_ONLY (the harness
# replaced by no-ops) and run windowed under strict validation; chapter 06's window and chapter
# 05's image equal the full build's, and a headless run is refused.
vkt_test(lesson_only_build LABEL "lesson_only;windowed" WINDOWED
         CMD "${CMAKE_CURRENT_SOURCE_DIR}/lesson_only.sh" "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/lesson_only"
             $<TARGET_FILE:xshot> $<TARGET_FILE:imgcheck> "${PROJECT_BINARY_DIR}/bin" "${VKT_TEST_OUT}/lesson_only"
         STDOUT_HAS "lesson-only build ok")
set_tests_properties(lesson_only_build PROPERTIES TIMEOUT 900)
# Every windowed chapter takes --present-mode (a device without the mode falls back to FIFO).
vkt_windowed_test(06_pipeline_windowed_immediate LABEL 06_pipeline PROGRAM 06_pipeline SIZE 320x240 ARGS --present-mode immediate)
vkt_windowed_test(09_depth_windowed_mailbox LABEL 09_depth PROGRAM 09_depth SIZE 320x240 ARGS --present-mode mailbox)
foreach(ch IN ITEMS 04_render_pass 06_pipeline 07_buffers 08_textures 09_depth)
  vkt_test(${ch}_bad_present_mode LABEL ${ch} EXIT 2 CMD $<TARGET_FILE:${ch}> --present-mode vsync
           STDERR_HAS "--present-mode expects fifo, mailbox or immediate")
endforeach()

# SIGINT, SIGTERM and SIGHUP end the loop cleanly: the last frame is finished and written, teardown
# runs under strict validation, and the exit code is 128 + the signal's number.
foreach(case "03_swapchain;TERM;143" "06_pipeline;INT;130" "09_depth;HUP;129")
  list(GET case 0 ch)
  list(GET case 1 sig)
  list(GET case 2 code)
  vkt_test(${ch}_signal_${sig} LABEL ${ch} CMD "${CMAKE_CURRENT_SOURCE_DIR}/signal.sh" ${sig} ${code} ${VKT_TEST_OUT}/${ch}_signal.png
           $<TARGET_FILE:${ch}> --headless --validation strict --frames 1000000 --size 64x48 --output ${VKT_TEST_OUT}/${ch}_signal.png
           STDOUT_HAS "signal run ok")
endforeach()

# Outputs: a full disk (an LD_PRELOAD shim fails writes with ENOSPC), a second output that cannot
# be written, targets that are FIFOs, links or folders; the extension must match the format.
add_library(enospc SHARED tools/enospc.c)
target_link_libraries(enospc PRIVATE dl)
vkt_test(06_pipeline_outputs LABEL 06_pipeline CMD "${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh" ${ch06} $<TARGET_FILE:enospc>
         "${CMAKE_CURRENT_BINARY_DIR}/outputs-test" STDOUT_HAS "outputs ok")
foreach(c "--output;x.jpg;.png" "--output-float;x.png;.pfm" "--timings;x.txt;.json")
  list(GET c 0 flag)
  list(GET c 1 file)
  list(GET c 2 ext)
  vkt_test(03_swapchain_extension_${ext} LABEL 03_swapchain EXIT 2 CMD ${ch03} ${flag} ${file}
           STDERR_HAS "${flag} writes \\${ext} files; got '${file}'")
endforeach()
# The pipeline cache on a full disk: a warning with the reason, and the run still succeeds.
vkt_test(07_buffers_cache_full_disk LABEL 07_buffers CMD $<TARGET_FILE:07_buffers> --headless --validation strict --size 32x24
         ENV "LD_PRELOAD=$<TARGET_FILE:enospc>" "VKT_FULL_DISK_PATH=${CMAKE_CURRENT_BINARY_DIR}/cache-full"
             "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cache-full"
         STDERR_HAS "warning: the pipeline cache was not saved: cannot write .*: No space left on device")

add_test(NAME 07_buffers_cache_parallel COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/pipeline_cache_parallel.sh" $<TARGET_FILE:07_buffers>
                                                 "${CMAKE_CURRENT_BINARY_DIR}/cache-parallel")
set_tests_properties(07_buffers_cache_parallel PROPERTIES LABELS 07_buffers
  ENVIRONMENT "XDG_RUNTIME_DIR=${VKT_TEST_RUNTIME_DIR};MESA_SHADER_CACHE_DISABLE=true;VK_DRIVER_FILES=${VKT_LAVAPIPE_ICD}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:" PASS_REGULAR_EXPRESSION "parallel cache ok")
# The depth sweep's CSV and chapter 08's mip dump on a full disk: exit 1, the reason, no file.
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/full-disk")
vkt_test(depth_sweep_full_disk LABEL 09_depth EXIT 1 CMD $<TARGET_FILE:depth_sweep> --validation strict
         --csv ${CMAKE_CURRENT_BINARY_DIR}/full-disk/sweep.csv
         ENV "LD_PRELOAD=$<TARGET_FILE:enospc>" "VKT_FULL_DISK_PATH=${CMAKE_CURRENT_BINARY_DIR}/full-disk"
         STDERR_HAS "cannot write .*sweep.csv: No space left on device" ABSENT ${CMAKE_CURRENT_BINARY_DIR}/full-disk/sweep.csv)
vkt_test(08_textures_dump_mips_full_disk LABEL 08_textures EXIT 1 CMD ${ch08} --headless --validation strict --size 32x32
         --dump-mips ${CMAKE_CURRENT_BINARY_DIR}/full-disk
         ENV "LD_PRELOAD=$<TARGET_FILE:enospc>" "VKT_FULL_DISK_PATH=${CMAKE_CURRENT_BINARY_DIR}/full-disk"
         STDERR_HAS "cannot write .*mip0.png: No space left on device" ABSENT ${CMAKE_CURRENT_BINARY_DIR}/full-disk/mip0.png)
vkt_class("outputs all or nothing" 03_swapchain_unwritable_output 06_pipeline_outputs depth_sweep_full_disk
          08_textures_dump_mips_full_disk)
# A material texture that cannot be decoded is a warning: the model still draws.
vkt_test(09_depth_broken_material_texture LABEL 09_depth CMD ${ch09} --headless --validation strict --size 64x48
         --model ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_texture.obj
         STDERR_HAS "warning: material \"broken\": image .*truncated.png: the file is truncated or corrupt.*; drawing it untextured")
# A signal in a windowed run: the same clean end as headless.
vkt_test(06_pipeline_windowed_signal_TERM LABEL "06_pipeline;windowed" WINDOWED CMD "${CMAKE_CURRENT_SOURCE_DIR}/signal.sh" TERM 143
         ${VKT_TEST_OUT}/06_windowed_signal.png $<TARGET_FILE:06_pipeline> --validation strict --frames 1000000 --size 64x48
         --output ${VKT_TEST_OUT}/06_windowed_signal.png STDOUT_HAS "signal run ok")

# The X server killed during a windowed run: the run ends as if its window had been closed (one
# warning, teardown, --output written, exit 0), not by Xlib's exit(1) with nothing written.
foreach(c IN ITEMS "03_swapchain; on .*fifo" "06_pipeline; on .*fifo" "10_pbr;pipeline(s) built"
                   "11_compute_particles;particle update: on")
  list(GET c 0 ch)
  list(GET c 1 line)
  vkt_test(${ch}_display_lost LABEL "${ch};windowed" CMD "${CMAKE_CURRENT_SOURCE_DIR}/display_lost.sh" $<TARGET_FILE:${ch}>
           ${VKT_TEST_OUT}/${ch}_display_lost.png "${line}" --size 64x48 STDOUT_HAS "display lost run ok")
endforeach()

# No Vulkan driver, for the rendering chapters too: one line, exit 1, nothing written.
foreach(ch IN ITEMS 03_swapchain 06_pipeline 09_depth)
  vkt_test(${ch}_no_driver LABEL ${ch} EXIT 1 CMD $<TARGET_FILE:${ch}> --headless --validation strict --output ${VKT_TEST_OUT}/${ch}_no_driver.png
           ENV ${VKT_NO_DRIVER_ENV} STDERR_HAS "^${ch}: error: no Vulkan driver found" STDERR_LINES_MAX 1
           ABSENT ${VKT_TEST_OUT}/${ch}_no_driver.png)
endforeach()

# An address-space limit (ulimit -v) too low to run: one line naming the limit and the minimum,
# exit 1, before anything starts, in every chapter (lavapipe, LLVM and the validation layer
# crashed, aborted or hung below about 850 MB). Chapter 10's environment scene at the limits where
# it did, and just above the minimum, where it runs.
foreach(ch IN ITEMS 01_instance 02_device 03_swapchain 04_render_pass 05_shaders 06_pipeline 07_buffers 08_textures
                    09_depth 10_pbr 11_compute_particles)
  vkt_test(${ch}_address_space_300mb LABEL ${ch} EXIT 1 CMD bash -c "ulimit -v 300000 && exec \"$0\"" $<TARGET_FILE:${ch}>
           STDERR_HAS "^${ch}: error: the address-space limit \\(ulimit -v\\) is 292 MiB. the chapters need at least 1024 MiB"
           STDERR_LINES_MAX 1)
endforeach()
foreach(kb 350000 450000 550000)
  vkt_test(10_pbr_address_space_${kb}kb LABEL 10_pbr EXIT 1
           CMD bash -c "ulimit -v ${kb} && exec \"$0\" --headless --validation strict --scene \"$1\"" $<TARGET_FILE:10_pbr>
               ${PROJECT_SOURCE_DIR}/assets/scenes/environment.json
           STDERR_HAS "the address-space limit \\(ulimit -v\\) is [0-9]+ MiB. the chapters need at least 1024 MiB"
           STDERR_LINES_MAX 1)
endforeach()
foreach(ch IN ITEMS 10_pbr 11_compute_particles)
  vkt_test(${ch}_address_space_1100mb LABEL ${ch}
           CMD bash -c "ulimit -v 1100000 && exec \"$0\" --headless --validation strict --size 64x48 --frames 2 --scene \"$1\""
               $<TARGET_FILE:${ch}> ${PROJECT_SOURCE_DIR}/assets/scenes/environment.json STDOUT_HAS "frames rendered: 2")
endforeach()

# ---- under the sanitizers: scripts/test.sh runs these from the asan preset as well ----
# (ctest --preset asan-smoke; stack-use-after-return detection on, copy elision only where the
# language guarantees it, so an object returned by value that others point into is caught.)
set_property(TEST 01_instance_strict 01_instance_leak_strict 02_device_strict 03_swapchain_clear_t0 06_pipeline_triangle
                  09_depth_model 09_depth_overlap_standard 05_shaders_checker 03_swapchain_signal_TERM APPEND PROPERTY LABELS asan)

# ---- accuracy against cost: the benchmark's reduced run, end to end ----
# Small images, one repeat: it proves the benchmark runs every setting of every knob and its
# reference, that the error does not rise as accuracy rises (within the stated tolerance), and that
# the derived bounds hold. No timing is asserted, and one repeat publishes none. Debian's python3
# runs it, with python3-numpy, python3-skimage and python3-matplotlib.
set(VKT_BENCH_ENV "XDG_RUNTIME_DIR=${VKT_TEST_RUNTIME_DIR};MESA_SHADER_CACHE_DISABLE=true;VK_DRIVER_FILES=${VKT_LAVAPIPE_ICD}")
add_test(NAME accuracy_cost_quick COMMAND ${VKT_DEBIAN_PYTHON} "${PROJECT_SOURCE_DIR}/bench/accuracy_cost.py" "${PROJECT_BINARY_DIR}"
                                          "${CMAKE_CURRENT_BINARY_DIR}/accuracy-quick" --quick --check --repeats=1)
# The check can fail: a chapter run, a reference or a row missing, error that rises with accuracy,
# a broken bound, a knob that changes nothing, black images, each planted in a copy of the build.
add_test(NAME accuracy_check_fails COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/accuracy_check_fails.py"
                                           "${PROJECT_BINARY_DIR}")
set_tests_properties(accuracy_cost_quick accuracy_check_fails PROPERTIES LABELS "bench" TIMEOUT 300
  ENVIRONMENT "${VKT_BENCH_ENV}" ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
set_tests_properties(accuracy_check_fails PROPERTIES PASS_REGULAR_EXPRESSION "10 of 10 cases as expected")
# The guard-cost variants still apply to the shaders (each patch's text found once, each variant
# compiles), and a patch whose text is gone is refused by name.
add_test(NAME guard_attribution_applies COMMAND ${VKT_DEBIAN_PYTHON} "${PROJECT_SOURCE_DIR}/bench/guard_cost.py"
         "${PROJECT_BINARY_DIR}" ${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE} "${CMAKE_CURRENT_BINARY_DIR}/guard-attribution"
         "--variants=${PROJECT_SOURCE_DIR}/bench/guard_attribution.json" --compile-only)
set_tests_properties(guard_attribution_applies PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "5 variant\\(s\\) compiled: plain normalizeFinite, plain H, no D floor, plain L, no position clamp")
add_test(NAME guard_attribution_stale_fails COMMAND ${VKT_DEBIAN_PYTHON} "${PROJECT_SOURCE_DIR}/bench/guard_cost.py"
         "${PROJECT_BINARY_DIR}" ${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE} "${CMAKE_CURRENT_BINARY_DIR}/guard-attribution-stale"
         "--variants=${CMAKE_CURRENT_SOURCE_DIR}/data/guard_attribution_stale.json" --compile-only)
set_tests_properties(guard_attribution_stale_fails PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "variant 'stale': pbr.frag holds 0 copies of")
# The timing method's interval and Pareto rules (bench/timing.py), and every measured figure on
# the pages against the committed data it is written from (bench/figures.py).
add_test(NAME bench_timing_self_test COMMAND ${VKT_DEBIAN_PYTHON} "${PROJECT_SOURCE_DIR}/bench/timing.py" --self-test)
add_test(NAME accuracy_metrics_self_test COMMAND ${VKT_DEBIAN_PYTHON} "${PROJECT_SOURCE_DIR}/bench/accuracy_cost.py" --self-test)
set_tests_properties(accuracy_metrics_self_test PROPERTIES LABELS "bench" PASS_REGULAR_EXPRESSION "accuracy metrics self-test ok")
# The pages as a reader meets them: size, prose share and specification links, within limits.
add_test(NAME page_report COMMAND ${VKT_DEBIAN_PYTHON} "${PROJECT_SOURCE_DIR}/tests/tools/page_report.py" "${PROJECT_SOURCE_DIR}")
set_tests_properties(page_report PROPERTIES LABELS "docs")
add_test(NAME figures_fresh COMMAND ${VKT_DEBIAN_PYTHON} "${PROJECT_SOURCE_DIR}/bench/figures.py" --check)
set_tests_properties(bench_timing_self_test PROPERTIES LABELS "bench" PASS_REGULAR_EXPRESSION "timing self-test ok")
set_tests_properties(figures_fresh PROPERTIES LABELS "docs" PASS_REGULAR_EXPRESSION " 0 stale")

# ---- numerics: chapter 10's shading functions over hard inputs, against a double reference ----
add_executable(numerics numerics/numerics.cpp)
target_link_libraries(numerics PRIVATE vkt::buffers vkt_warnings)
set_target_properties(numerics PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
add_dependencies(numerics spirv)
vkt_test(numerics_harness LABEL numerics CMD $<TARGET_FILE:numerics> --validation strict
         --albedo ${VKT_TEST_OUT}/albedo.csv --report ${VKT_TEST_OUT}/numerics.md --json ${VKT_TEST_OUT}/numerics.json
         STDOUT_HAS "coverage: distinct values per input: N.x [0-9][0-9][0-9][0-9][0-9][0-9][0-9]"
                    "[0-9][0-9][0-9][0-9][0-9][0-9][0-9] inputs in [0-9]+ families: 0 non-finite outputs of ours, 0 not black for a NaN or infinite input, 0 outside the precision bound in some channel \\(worst: [0-9.e-]+ of the bound\\), 0 falloffs outside theirs"
                    "guide: the light on the surface: L = normalize\\(0\\) is NaN"
                    "0 non-finite or outside \\[0, 1\\], 0 outside the bound or the contract" "directional albedo"
                    "integrators over [0-9]+ states: 0 non-finite steps where float can be finite, [0-9]+ at the point mass's centre or overflowing \\(as float must\\), 0 outside the bound"
                    # lavapipe offers shaderFloat16: the fp16 evaluation runs, and its floors are proven needed.
                    "fp16: [0-9][0-9][0-9][0-9][0-9][0-9][0-9] inputs: 0 non-finite outputs, 0 not black for a NaN or infinite input, 0 outside the fp16 bound"
                    "with float's floors instead of fp16's: [1-9][0-9]* inputs with NaN or Inf"
                    "weak white furnace \\(Smith G1 of GGX\\)"
                    # A device that flushes denormals (no DenormPreserve) is within the bound too.
                    "denormals flushed \\(fp32\\): [1-9][0-9]* inputs hold a denormal; computed with them flushed, 0 outside"
                    "denormals flushed \\(fp16\\): [1-9][0-9]* inputs hold a denormal; computed with them flushed, 0 outside"
                    "fp16: 0 of the [0-9]+ channels written are not fp16 values")
# Each plausible bug planted in a copy of the shading or colour functions makes the harness fail.
add_test(NAME numerics_planted_bugs COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/numerics_planted.py"
         $<TARGET_FILE:numerics> "${PROJECT_SOURCE_DIR}/shaders" "${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE}")
set_tests_properties(numerics_planted_bugs PROPERTIES LABELS "numerics" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "\n10 of 10 planted bugs caught. the copy without one passes. 1 of 1 conformant rewrites pass"
  ENVIRONMENT "XDG_RUNTIME_DIR=${VKT_TEST_RUNTIME_DIR};MESA_SHADER_CACHE_DISABLE=true;VK_DRIVER_FILES=${VKT_LAVAPIPE_ICD}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
# No reliance on undefined NaN behaviour: every min, max, clamp, step and smoothstep in the shaders
# has operands proven not NaN, an annotation with its reason, or an entry with its reason on
# tests/data/nan_guard_pending.txt, and an entry that matches no finding fails; proven able to fail
# on unguarded calls, guards removed and broken annotations planted in copies of the shaders.
add_test(NAME nan_guard COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/nan_guard_check.py"
                                "${PROJECT_SOURCE_DIR}")
add_test(NAME nan_guard_can_fail COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/nan_guard_check.py"
                                         "${PROJECT_SOURCE_DIR}" --self-test)
set_tests_properties(nan_guard PROPERTIES LABELS "numerics" PASS_REGULAR_EXPRESSION "\n0 unguarded, 0 stale, 0 malformed: PASS")
set_tests_properties(nan_guard_can_fail PROPERTIES LABELS "numerics"
  PASS_REGULAR_EXPRESSION "nan guard self-test: 19 of 19 planted cases caught. the copy without one passes")


# ---- Chapter 10 ----
include(pbr/chapter10.cmake)

# ---- Chapter 11 ----
include(particles/chapter11.cmake)

# ---- Hostile files for chapters 10 and 11 ----
include(hostile/hostile.cmake)

# ---- The printed outputs the pages quote ----
include(docs_outputs.cmake)
