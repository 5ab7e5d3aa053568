add_library(proctex_texture
  atlas.cpp
  atlas_gutter.cpp
  bake.cpp
  conventions.cpp
  evaluator.cpp
  image_texture.cpp
  tile_cache.cpp
  tiled_texture.cpp
  tiled_texture_writer.cpp
  parameters.cpp
  points.cpp
  region.cpp
  probe.cpp
  trace.cpp
  texture.cpp
  detail/atlas_mesh.cpp
  detail/uv_raster.cpp)
add_library(proctex::texture ALIAS proctex_texture)
target_link_libraries(proctex_texture PUBLIC proctex::lang proctex::vm proctex::ir
  proctex::noise proctex::image proctex::mesh proctex::base proctex_options)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME texture_test
    SOURCES atlas_test.cpp
      fields_test.cpp
      tiled_texture_test.cpp
    LIBS proctex::texture)
endif()
