add_library(proctex_texture
  bake.cpp
  evaluator.cpp
  parameters.cpp
  points.cpp
  texture.cpp)
add_library(proctex::texture ALIAS proctex_texture)
target_link_libraries(proctex_texture PUBLIC proctex::lang proctex::vm proctex::ir
  proctex::noise proctex::image proctex::base proctex_options)
