add_library(proctex_mesh
  mesh_io.cpp
  normals.cpp
  detail/mesh_message.cpp
  detail/off_reader.cpp)
add_library(proctex::mesh ALIAS proctex_mesh)
target_link_libraries(proctex_mesh PUBLIC proctex::base proctex_options PRIVATE assimp::assimp)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME mesh_test
    SOURCES mesh_test.cpp off_reader_test.cpp
    LIBS proctex::mesh)
endif()
