add_library(proctex_lang
  compiler.cpp
  detail/token.cpp
  detail/lexer.cpp
  detail/scanner.cpp
  detail/preprocessor.cpp
  detail/pp_expression.cpp
  detail/parser.cpp
  detail/parser_expr.cpp
  detail/types.cpp
  detail/builtins.cpp
  detail/checker.cpp
  detail/checker_expr.cpp
  detail/const_eval.cpp
  detail/prescan.cpp
  detail/lower_expr.cpp
  detail/lower_stmt.cpp
  detail/lower_call.cpp
  detail/lower_program.cpp)
add_library(proctex::lang ALIAS proctex_lang)
target_link_libraries(proctex_lang PUBLIC proctex::ir proctex::base proctex_options)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME lang_test
    SOURCES lexer_test.cpp
      parser_test.cpp
      checker_test.cpp
      lowering_test.cpp
      ${PROJECT_SOURCE_DIR}/tests/support/vm_constant_evaluator.cpp
    LIBS proctex::lang proctex::vm)
  target_include_directories(lang_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endif()
