# Tests that span modules (here: noise judged by the image module's spectra).
proctex_add_test(NAME integration_test
  SOURCES noise_spectrum_test.cpp
  LIBS proctex::noise proctex::image)

# The fuzzers' findings, replayed (fuzz/regressions).
proctex_add_test(NAME fuzz_regressions_test
  SOURCES fuzz_regressions_test.cpp
  LIBS proctex::mesh proctex::image)
target_compile_definitions(fuzz_regressions_test PRIVATE PROCTEX_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/fuzz/regressions")
