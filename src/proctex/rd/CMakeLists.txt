add_library(proctex_rd
  grid.cpp
  domain.cpp
  cell_solver.cpp
  model.cpp
  resample.cpp
  solver.cpp
  turing_model.cpp
  meinhardt_model.cpp
  gray_scott_model.cpp
  models.cpp
  ptl_model.cpp
  colormap.cpp
  kernels.cpp
  kernels_generic.cpp
  kernels_avx2.cpp
  kernels_avx512.cpp)
add_library(proctex::rd ALIAS proctex_rd)
target_link_libraries(proctex_rd PUBLIC proctex::texture proctex::surface proctex::image proctex::base
  proctex_options)
# The same kernel source compiled per instruction set; chosen at run time (proctex::active_isa).
set_source_files_properties(kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "${PROCTEX_ISA_FLAGS_avx2}")
set_source_files_properties(kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "${PROCTEX_ISA_FLAGS_avx512}")

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME rd_test HAS_SLOW
    SOURCES rd_diffusion_test.cpp
      rd_solver_test.cpp
      rd_pattern_test.cpp
      rd_model_test.cpp
      rd_surface_test.cpp
    LIBS proctex::rd proctex::surface)
  target_compile_definitions(rd_test PRIVATE PROCTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
