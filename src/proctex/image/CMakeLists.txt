add_library(proctex_image
  color.cpp
  image_io.cpp
  image_rows.cpp
  tiled_exr.cpp
  plot.cpp
  spectrum.cpp
  spectrum_figure.cpp
  detail/bitmap_font.cpp
  detail/exr.cpp
  detail/npy.cpp
  detail/oiio_reader.cpp
  detail/png.cpp
  detail/png_encode.cpp)
add_library(proctex::image ALIAS proctex_image)

# Linked through pkg-config, not the OpenImageIO::OpenImageIO target: Debian 12's CMake package
# for OpenImageIO lists /usr/include/opencv4 as an include directory, so generation fails on any
# machine without the OpenCV headers. The pkg-config file describes the library correctly.
pkg_check_modules(OPENIMAGEIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(ZLIB REQUIRED)  # the PNG encoder deflates strips in parallel itself (detail/png_encode.h)

# OpenImageIO only in a module loaded when a JPEG or TIFF is read (detail/oiio_reader.h):
# linking it would cost every run of the program 0.36 s of library loading.
add_library(proctex_image_oiio MODULE detail/oiio_module.cpp)
target_link_libraries(proctex_image_oiio PRIVATE proctex_options PkgConfig::OPENIMAGEIO)
target_include_directories(proctex_image_oiio PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(proctex_image_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME proctex_image_oiio)
add_dependencies(proctex_image proctex_image_oiio)
target_compile_definitions(proctex_image PRIVATE
  PROCTEX_OIIO_MODULE="$<TARGET_FILE:proctex_image_oiio>")

target_link_libraries(proctex_image
  PUBLIC proctex_options proctex::base
  PRIVATE PkgConfig::OPENEXR PkgConfig::LIBPNG ZLIB::ZLIB PkgConfig::FFTW3F ${CMAKE_DL_LIBS})

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME image_test
    SOURCES color_test.cpp image_io_test.cpp plot_test.cpp spectrum_test.cpp
    LIBS proctex::image PkgConfig::LIBPNG)
endif()
