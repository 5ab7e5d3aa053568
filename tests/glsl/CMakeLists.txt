# PTL on the GPU: the texture library as GLSL, validated by glslang and rendered by headless
# Chromium against `proctex bake` (labelled browser: it needs Chromium and web/node_modules).
add_test(NAME glsl.validate
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/glsl_library_test.py validate
    $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples/textures)
set_tests_properties(glsl.validate PROPERTIES LABELS quick)
add_test(NAME glsl.pixels
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/glsl_library_test.py pixels
    $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples/textures)
set_tests_properties(glsl.pixels PROPERTIES LABELS "browser" TIMEOUT 600)
add_test(NAME glsl.conformance
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/glsl_conformance_test.py
    $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/tests/lang)
set_tests_properties(glsl.conformance PROPERTIES LABELS "browser" TIMEOUT 600)
add_test(NAME glsl.pasted
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pasted_shaders_test.py $<TARGET_FILE:proctex>)
set_tests_properties(glsl.pasted PROPERTIES LABELS "browser" TIMEOUT 300)
