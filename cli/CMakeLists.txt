add_executable(proctex
  main.cpp
  huge_page_allocation.cpp
  bake_command.cpp
  check_command.cpp
  glsl_command.cpp
  glsl_json.cpp
  info_command.cpp
  ir_command.cpp
  noise_command.cpp
  noise_options.cpp
  point_file.cpp
  progress.cpp
  rd_command.cpp
  rd_options.cpp
  rd_surface.cpp
  rd_job.cpp
  field_options.cpp
  output_options.cpp
  cell_textures.cpp
  render_command.cpp
  spectrum_command.cpp
  surface_command.cpp
  surface_figures.cpp
  synth_command.cpp
  synth_surface.cpp
  synth_score_command.cpp
  texture_loading.cpp)
target_link_libraries(proctex PRIVATE proctex::glsl proctex::render proctex::rd proctex::synth proctex::surface proctex::mesh proctex::texture proctex::noise proctex::image proctex::base
  CLI11::CLI11 nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus proctex_options)
target_include_directories(proctex PRIVATE ${PROJECT_SOURCE_DIR})
