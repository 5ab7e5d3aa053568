# The PTL conformance suite: one test case per .ptl program under this directory.
proctex_add_test(NAME lang_conformance_test
  SOURCES conformance_test.cpp
  LIBS proctex::texture)
target_compile_definitions(lang_conformance_test PRIVATE
  PROCTEX_LANG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
