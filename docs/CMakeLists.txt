# The docs quote code through tagged regions; the build renders them into <build>/docs with the code
# in place, and the docs_snippets test fails when a doc names a tag (or an image) that does not exist.
add_executable(docsnip "${PROJECT_SOURCE_DIR}/scripts/docsnip.cpp")
target_link_libraries(docsnip PRIVATE vkt_warnings)

file(GLOB VKT_DOCS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.md")
file(GLOB_RECURSE VKT_DOC_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/common/*" "${PROJECT_SOURCE_DIR}/chapters/*"
     "${PROJECT_SOURCE_DIR}/shaders/*")
add_custom_command(OUTPUT "${PROJECT_BINARY_DIR}/docs/.stamp"
  COMMAND docsnip --root "${PROJECT_SOURCE_DIR}" --out "${PROJECT_BINARY_DIR}/docs" ${VKT_DOCS}
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${CMAKE_CURRENT_SOURCE_DIR}/images" "${PROJECT_BINARY_DIR}/docs/images"
  COMMAND ${CMAKE_COMMAND} -E touch "${PROJECT_BINARY_DIR}/docs/.stamp"
  DEPENDS docsnip ${VKT_DOCS} ${VKT_DOC_SOURCES}
  COMMENT "Rendering docs with their code snippets")
add_custom_target(docs ALL DEPENDS "${PROJECT_BINARY_DIR}/docs/.stamp")

if(VKT_BUILD_TESTS)
  add_test(NAME docs_snippets COMMAND docsnip --root "${PROJECT_SOURCE_DIR}" --check ${VKT_DOCS})
  set_tests_properties(docs_snippets PROPERTIES LABELS "docs")
endif()
