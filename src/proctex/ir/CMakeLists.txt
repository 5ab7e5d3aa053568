add_library(proctex_ir
  program.cpp)
add_library(proctex::ir ALIAS proctex_ir)
target_link_libraries(proctex_ir PUBLIC proctex::base proctex_options)
