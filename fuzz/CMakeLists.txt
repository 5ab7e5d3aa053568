# The front-end fuzzer (libFuzzer; needs clang). Built only by the `fuzz` preset.
add_executable(ptl_fuzzer ptl_fuzzer.cpp)
target_link_libraries(ptl_fuzzer PRIVATE proctex::lang proctex::vm proctex::ir proctex_options)
target_link_options(ptl_fuzzer PRIVATE -fsanitize=fuzzer)
