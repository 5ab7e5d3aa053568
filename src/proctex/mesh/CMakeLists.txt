# What Assimp does (import and merge) is its own library, used by the helper program that runs it
# in a process of its own (import_helper_main.cpp); the mesh library starts that program.
add_library(proctex_mesh_assimp
  detail/assimp_import.cpp
  detail/mesh_message.cpp)
target_link_libraries(proctex_mesh_assimp PUBLIC proctex::base proctex_options PRIVATE assimp::assimp)

add_executable(proctex-mesh-import import_helper_main.cpp)
target_link_libraries(proctex-mesh-import PRIVATE proctex_mesh_assimp)
# Beside the proctex program, where an installed layout looks for it first.
set_target_properties(proctex-mesh-import PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli)

add_library(proctex_mesh
  mesh_io.cpp
  normals.cpp
  detail/off_reader.cpp
  detail/ply_header_check.cpp)
add_library(proctex::mesh ALIAS proctex_mesh)
target_link_libraries(proctex_mesh PUBLIC proctex::base proctex_options PRIVATE proctex_mesh_assimp)
target_compile_definitions(proctex_mesh PRIVATE PROCTEX_MESH_IMPORT_HELPER="$<TARGET_FILE:proctex-mesh-import>")
add_dependencies(proctex_mesh proctex-mesh-import)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME mesh_test
    SOURCES mesh_test.cpp off_reader_test.cpp
    LIBS proctex::mesh)
endif()
