# Command-line tests: shell scripts run against the built proctex binary.

add_test(NAME cli.spectrum
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spectrum_test.sh $<TARGET_FILE:proctex>)
set_tests_properties(cli.spectrum PROPERTIES LABELS quick)
add_test(NAME cli.noise COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/noise_test.sh $<TARGET_FILE:proctex>)
set_tests_properties(cli.noise PROPERTIES LABELS quick)
add_test(NAME architecture.includes COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-includes)
set_tests_properties(architecture.includes PROPERTIES LABELS quick)
add_test(NAME architecture.kernel_symbols
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-kernel-symbols $<TARGET_OBJECTS:proctex_noise>
  $<TARGET_OBJECTS:proctex_rd>)
set_tests_properties(architecture.kernel_symbols PROPERTIES LABELS quick)
add_test(NAME cli.ptl
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ptl_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples/textures)
set_tests_properties(cli.ptl PROPERTIES LABELS quick)
add_test(NAME cli.rd
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rd_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples/rd)
set_tests_properties(cli.rd PROPERTIES LABELS quick)
add_test(NAME cli.render
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli.render PROPERTIES LABELS quick)
add_test(NAME cli.rd_surface
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rd_surface_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli.rd_surface PROPERTIES LABELS quick)
add_test(NAME cli.surface
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/surface_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli.surface PROPERTIES LABELS quick)
add_test(NAME cli.synth_score
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/synth_score_test.sh $<TARGET_FILE:proctex>)
set_tests_properties(cli.synth_score PROPERTIES LABELS quick)
add_test(NAME cli.synth
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/synth_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli.synth PROPERTIES LABELS quick)
add_test(NAME cli.readers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readers_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli.readers PROPERTIES LABELS quick)
add_test(NAME cli.gallery_page COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gallery_page_test.py)
set_tests_properties(cli.gallery_page PROPERTIES LABELS quick)
add_test(NAME cli.glsl
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/glsl_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples/textures)
set_tests_properties(cli.glsl PROPERTIES LABELS quick)
add_test(NAME cli.jobs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jobs_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli.jobs PROPERTIES LABELS quick)
