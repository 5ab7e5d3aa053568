# What Assimp does (import and merge) runs in a helper program of its own
# (import_helper_main.cpp), which the mesh library starts; the two share only the message format
# (detail/mesh_message.h), so programs using the mesh library do not link Assimp.
add_executable(proctex-mesh-import import_helper_main.cpp detail/assimp_import.cpp detail/mesh_message.cpp)
target_link_libraries(proctex-mesh-import PRIVATE proctex::base proctex_options assimp::assimp)
# Beside the proctex program, where an installed layout looks for it first.
set_target_properties(proctex-mesh-import PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli)

add_library(proctex_mesh
  mesh_io.cpp
  normals.cpp
  detail/mesh_message.cpp
  detail/off_reader.cpp
  detail/ply_header_check.cpp)
add_library(proctex::mesh ALIAS proctex_mesh)
target_link_libraries(proctex_mesh PUBLIC proctex::base proctex_options)
target_compile_definitions(proctex_mesh PRIVATE PROCTEX_MESH_IMPORT_HELPER="$<TARGET_FILE:proctex-mesh-import>")
add_dependencies(proctex_mesh proctex-mesh-import)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME mesh_test
    SOURCES mesh_test.cpp off_reader_test.cpp
    LIBS proctex::mesh)
endif()
