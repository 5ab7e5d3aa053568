add_library(proctex_render
  shapes.cpp
  lathe.cpp
  object_scene.cpp
  scene_file.cpp
  film.cpp
  tessellate.cpp
  deformation.cpp
  renderer.cpp
  detail/embree_scene.cpp
  detail/fields.cpp
  detail/geometry_inputs.cpp
  detail/prepared.cpp
  detail/shading.cpp
  detail/tile_merge.cpp)
add_library(proctex::render ALIAS proctex_render)
target_link_libraries(proctex_render PUBLIC proctex::texture proctex::surface proctex::mesh proctex::image
  proctex::base proctex_options PRIVATE embree tomlplusplus::tomlplusplus)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME render_test
    SOURCES shapes_test.cpp
      lathe_test.cpp
      scene_file_test.cpp
      renderer_test.cpp
      curvature_inputs_test.cpp
    LIBS proctex::render)
  target_compile_definitions(render_test PRIVATE PROCTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
