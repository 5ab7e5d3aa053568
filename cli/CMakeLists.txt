add_executable(proctex
  main.cpp
  noise_command.cpp
  noise_options.cpp
  spectrum_command.cpp)
target_link_libraries(proctex PRIVATE proctex::noise proctex::image proctex::base
  CLI11::CLI11 nlohmann_json::nlohmann_json proctex_options)
target_include_directories(proctex PRIVATE ${PROJECT_SOURCE_DIR})
