add_executable(proctex
  main.cpp
  huge_page_allocation.cpp
  bake_command.cpp
  check_command.cpp
  glsl_command.cpp
  glsl_json.cpp
  serve_command.cpp
  serve/confined_path.cpp
  serve/cpu_jobs.cpp
  serve/editor_server.cpp
  serve/library_files.cpp
  serve/probe_requests.cpp
  info_command.cpp
  ir_command.cpp
  maketx_command.cpp
  noise_command.cpp
  noise_options.cpp
  point_file.cpp
  progress.cpp
  rd_command.cpp
  rd_options.cpp
  rd_surface.cpp
  rd_job.cpp
  field_options.cpp
  job_file.cpp
  job_split.cpp
  jobs_command.cpp
  merge_command.cpp
  frame_options.cpp
  output_options.cpp
  cell_textures.cpp
  render_command.cpp
  show_probe.cpp
  spectrum_command.cpp
  surface_command.cpp
  surface_figures.cpp
  synth_command.cpp
  synth_surface.cpp
  synth_score_command.cpp
  texture_loading.cpp
  version_text.cpp)
target_link_libraries(proctex PRIVATE proctex::glsl proctex::render proctex::rd proctex::synth proctex::surface proctex::mesh proctex::texture proctex::noise proctex::image proctex::base
  CLI11::CLI11 nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus proctex_options)
target_include_directories(proctex PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(proctex PRIVATE PROCTEX_VERSION="${PROJECT_VERSION}")

# The live editor's HTTP server (Debian's cpp-httplib) and the page it serves, bundled from web/
# into the build directory when Node.js and web/node_modules are there (scripts/setup).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(proctex PRIVATE PkgConfig::HTTPLIB)
set(PROCTEX_WEB_BUILD_DIR ${PROJECT_BINARY_DIR}/web)
target_compile_definitions(proctex PRIVATE PROCTEX_WEB_DIR="${PROCTEX_WEB_BUILD_DIR}")
find_program(PROCTEX_NODE node)
if(PROCTEX_NODE AND EXISTS ${PROJECT_SOURCE_DIR}/web/node_modules)
  file(GLOB PROCTEX_WEB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/src/*)
  add_custom_command(OUTPUT ${PROCTEX_WEB_BUILD_DIR}/index.html ${PROCTEX_WEB_BUILD_DIR}/editor.js
    COMMAND ${PROCTEX_NODE} ${PROJECT_SOURCE_DIR}/web/build.mjs ${PROCTEX_WEB_BUILD_DIR}
    DEPENDS ${PROCTEX_WEB_SOURCES} ${PROJECT_SOURCE_DIR}/web/build.mjs ${PROJECT_SOURCE_DIR}/web/package-lock.json
    COMMENT "Bundling the editor page (web/)")
  add_custom_target(proctex_web ALL DEPENDS ${PROCTEX_WEB_BUILD_DIR}/index.html)
else()
  message(STATUS "proctex serve: Node.js or web/node_modules missing, the editor page is not bundled (run scripts/setup)")
endif()
