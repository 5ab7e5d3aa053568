# The libFuzzer targets (need clang). Built only by the `fuzz` preset; scripts/fuzz runs them.
function(proctex_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} proctex_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

proctex_add_fuzzer(ptl_fuzzer proctex::lang proctex::vm proctex::ir)
proctex_add_fuzzer(ir_fuzzer proctex::vm proctex::ir)
proctex_add_fuzzer(mesh_fuzzer proctex::mesh)
proctex_add_fuzzer(image_fuzzer proctex::image)
proctex_add_fuzzer(scene_fuzzer proctex::render)
target_compile_definitions(scene_fuzzer PRIVATE PROCTEX_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
