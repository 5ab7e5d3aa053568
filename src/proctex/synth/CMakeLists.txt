find_package(Eigen3 REQUIRED NO_MODULE)

add_library(proctex_synth
  pyramid.cpp
  coord_map.cpp
  vector_set.cpp
  search.cpp
  score.cpp
  neighbourhood.cpp
  appearance.cpp
  exemplar_edges.cpp
  coherence.cpp
  wei_levoy.cpp
  synthesis.cpp
  surface_neighbourhood.cpp
  surface_synthesis.cpp
  surface_score.cpp)
add_library(proctex::synth ALIAS proctex_synth)
target_link_libraries(proctex_synth PUBLIC proctex::surface proctex::image proctex::base proctex_options PRIVATE Eigen3::Eigen)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME synth_test HAS_SLOW
    SOURCES pyramid_test.cpp search_test.cpp score_test.cpp synthesis_test.cpp quality_test.cpp surface_neighbourhood_test.cpp surface_synthesis_test.cpp
    LIBS proctex::synth)
  target_compile_definitions(synth_test PRIVATE PROCTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
