add_library(proctex_image
  color.cpp
  image_io.cpp
  plot.cpp
  spectrum.cpp
  spectrum_figure.cpp
  detail/bitmap_font.cpp
  detail/npy.cpp)
add_library(proctex::image ALIAS proctex_image)

# Linked through pkg-config, not the OpenImageIO::OpenImageIO target: Debian 12's CMake package
# for OpenImageIO lists /usr/include/opencv4 as an include directory, so generation fails on any
# machine without the OpenCV headers. The pkg-config file describes the library correctly.
pkg_check_modules(OPENIMAGEIO REQUIRED IMPORTED_TARGET OpenImageIO)

target_link_libraries(proctex_image
  PUBLIC proctex_options proctex::base
  PRIVATE PkgConfig::OPENIMAGEIO PkgConfig::FFTW3F)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME image_test
    SOURCES color_test.cpp image_io_test.cpp plot_test.cpp spectrum_test.cpp
    LIBS proctex::image)
endif()
