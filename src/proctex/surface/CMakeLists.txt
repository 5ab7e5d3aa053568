add_library(proctex_surface
  surface_mesh.cpp
  sampling.cpp
  spatial_grid.cpp
  walk.cpp
  relax.cpp
  cells.cpp
  laplacian.cpp
  field.cpp
  field_files.cpp
  cell_ply.cpp
  pipeline.cpp
  retile.cpp
  statistics.cpp
  hierarchy.cpp
  direction_field.cpp
  sweep.cpp
  curvature.cpp
  geodesic.cpp
  geometry_inputs.cpp
  weld.cpp)
add_library(proctex::surface ALIAS proctex_surface)
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(proctex_surface PUBLIC proctex::mesh proctex::base proctex_options PRIVATE Eigen3::Eigen)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME surface_test HAS_SLOW
    SOURCES surface_mesh_test.cpp
      relax_test.cpp
      cells_test.cpp
      laplacian_test.cpp
      scan_test.cpp
      field_test.cpp
      field_files_test.cpp
      hierarchy_test.cpp
      direction_field_test.cpp
      sweep_test.cpp
      curvature_test.cpp
      geodesic_test.cpp
    LIBS proctex::surface Eigen3::Eigen)
  target_compile_definitions(surface_test PRIVATE PROCTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
