add_library(proctex_noise
  lattice.cpp
  noise.cpp
  noise_spec.cpp
  range.cpp
  sampling.cpp
  spline.cpp
  building_blocks_batch.cpp
  kernels_generic.cpp
  kernels_avx2.cpp
  kernels_avx512.cpp)
add_library(proctex::noise ALIAS proctex_noise)
target_link_libraries(proctex_noise PUBLIC proctex::base proctex_options)
# The same kernel source compiled per instruction set; chosen at run time (proctex::active_isa).
set_source_files_properties(kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "${PROCTEX_ISA_FLAGS_avx2}")
set_source_files_properties(kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "${PROCTEX_ISA_FLAGS_avx512}")

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME noise_test HAS_SLOW
    SOURCES perlin_reference_test.cpp
      noise_lattice_test.cpp
      noise_continuity_gradient_test.cpp
      noise_fractal_test.cpp
      noise_range_test.cpp
      noise_batch_test.cpp
      noise_periodic_test.cpp
    LIBS proctex::noise)
endif()

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME noise_blocks_test
    SOURCES building_blocks_test.cpp
    LIBS proctex::noise)
endif()
