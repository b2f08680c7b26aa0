# libFuzzer targets for every parser of untrusted input (scripts/fuzz.sh builds and runs them).
# Configured only with -DVKT_FUZZ=ON and clang, whose flags add -fsanitize=fuzzer-no-link.
foreach(target IN ITEMS "fuzz_spirv;shaders" "fuzz_image;textures" "fuzz_obj;depth" "fuzz_pipeline_cache;buffers"
                    "fuzz_scene;pbr" "fuzz_gltf;pbr" "fuzz_hdr;pbr" "fuzz_particles;particles" "fuzz_printable;base" "fuzz_tga;base" "fuzz_mtl;pbr")
  list(GET target 0 name)
  list(GET target 1 module)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vkt::${module})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
endforeach()
