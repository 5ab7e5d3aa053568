# Tests that span modules (here: noise judged by the image module's spectra).
proctex_add_test(NAME integration_test
  SOURCES noise_spectrum_test.cpp
  LIBS proctex::noise proctex::image)
