# The PTL conformance suite: one test case per .ptl program under this directory.
proctex_add_test(NAME lang_conformance_test
  SOURCES conformance_test.cpp
  LIBS proctex::texture)
target_compile_definitions(lang_conformance_test PRIVATE
  PROCTEX_LANG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The front end's constant evaluation against the executors, on special values.
proctex_add_test(NAME lang_const_semantics_test
  SOURCES const_semantics_test.cpp
  LIBS proctex::texture)
