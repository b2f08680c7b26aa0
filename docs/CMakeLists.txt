# The pages' sources are in docs/src/; the rendered pages, with the code in place, are committed in
# docs/ where readers browse the repository. `cmake --build <dir> --target render-docs` rewrites
# them; the docs_fresh test fails when a committed page differs from a fresh rendering (or names a
# tag, folder or image that does not exist), so they cannot drift from the code.
add_executable(docsnip "${PROJECT_SOURCE_DIR}/scripts/docsnip.cpp")
target_link_libraries(docsnip PRIVATE vkt_warnings)

file(GLOB VKT_DOC_PAGES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.md")
add_custom_target(render-docs
  COMMAND docsnip --root "${PROJECT_SOURCE_DIR}" --out "${CMAKE_CURRENT_SOURCE_DIR}" ${VKT_DOC_PAGES}
  COMMENT "Rendering docs/src/*.md into docs/")

if(VKT_BUILD_TESTS)
  add_test(NAME docs_fresh COMMAND docsnip --root "${PROJECT_SOURCE_DIR}" --compare "${CMAKE_CURRENT_SOURCE_DIR}" ${VKT_DOC_PAGES})
  set_tests_properties(docs_fresh PROPERTIES LABELS "docs")
endif()
