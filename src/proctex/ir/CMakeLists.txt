add_library(proctex_ir
  assembler.cpp
  conventions.cpp
  fold_constants.cpp
  mark_uniform.cpp
  optimize.cpp
  printer.cpp
  program.cpp
  remove_dead_code.cpp
  verify.cpp)
add_library(proctex::ir ALIAS proctex_ir)
target_link_libraries(proctex_ir PUBLIC proctex::base proctex_options)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME ir_test
    SOURCES ir_text_test.cpp ir_passes_test.cpp
    LIBS proctex::ir)
endif()
