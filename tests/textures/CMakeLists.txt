proctex_add_test(NAME texture_examples_test
  SOURCES texture_examples_test.cpp
  LIBS proctex::texture)
target_compile_definitions(texture_examples_test PRIVATE
  PROCTEX_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/textures"
  PROCTEX_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
