# GLSL ES 3.00 code generation for `proctex glsl`.

# The noise library: GLSL versions of src/proctex/noise (noise_glsl.h) and the container that
# collects GLSL definitions once each (glsl_library.h).
add_library(proctex_glsl_noise
  glsl_library.cpp
  noise_glsl.cpp)
add_library(proctex::glsl_noise ALIAS proctex_glsl_noise)
target_link_libraries(proctex_glsl_noise PUBLIC proctex::noise proctex::ir proctex::base proctex_options)

if(PROCTEX_BUILD_TESTS)
  # Compiles generated shaders with glslangValidator (Debian glslang-tools); the tests that need
  # it are skipped when it is not installed.
  find_program(PROCTEX_GLSLANG_VALIDATOR glslangValidator)
  proctex_add_test(NAME noise_glsl_test HAS_SLOW
    SOURCES noise_glsl_test.cpp
    LIBS proctex::glsl_noise)
  target_compile_definitions(noise_glsl_test PRIVATE
    PROCTEX_GLSLANG_VALIDATOR="$<IF:$<BOOL:${PROCTEX_GLSLANG_VALIDATOR}>,${PROCTEX_GLSLANG_VALIDATOR},>")
endif()

# The shader emitter (proctex_glsl, linking proctex_glsl_noise) goes below.
add_library(proctex_glsl
  emitter.cpp
  detail/control_flow.cpp
  detail/glsl_text.cpp
  detail/instruction_text.cpp
  detail/vm_helpers.cpp)
add_library(proctex::glsl ALIAS proctex_glsl)
target_link_libraries(proctex_glsl PUBLIC proctex::glsl_noise proctex::ir proctex::base proctex_options)
