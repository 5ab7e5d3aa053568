include(GoogleTest)
# proctex_add_test(NAME name [HAS_SLOW] SOURCES a_test.cpp ... LIBS lib ...)
# One gtest binary per module. With HAS_SLOW, tests whose name contains "Slow" are registered
# under the label "slow" and the rest under "quick", so `ctest -L quick` is the fast set for
# development; without it, the whole binary is one quick test.
function(proctex_add_test)
  cmake_parse_arguments(T "HAS_SLOW" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main proctex_options)
  if(NOT T_HAS_SLOW)
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
    set_tests_properties(${T_NAME} PROPERTIES LABELS quick)
    return()
  endif()
  add_test(NAME ${T_NAME}.quick COMMAND ${T_NAME} --gtest_filter=-*Slow*:*/*Slow*)
  set_tests_properties(${T_NAME}.quick PROPERTIES LABELS quick)
  add_test(NAME ${T_NAME}.slow COMMAND ${T_NAME} --gtest_filter=*Slow*)
  set_tests_properties(${T_NAME}.slow PROPERTIES LABELS slow)
endfunction()
