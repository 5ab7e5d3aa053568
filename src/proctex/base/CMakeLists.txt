add_library(proctex_base
  atomic_file.cpp
  diagnostic.cpp
  companion_files.cpp
  cpu.cpp
  child_process.cpp
  page_buffer.cpp
  parallel.cpp)
add_library(proctex::base ALIAS proctex_base)
target_link_libraries(proctex_base PUBLIC proctex_options TBB::tbb PRIVATE ${CMAKE_DL_LIBS})
# Where an installed program finds its companion files, relative to its bin/ directory.
target_compile_definitions(proctex_base PRIVATE
  PROCTEX_COMPANION_INSTALL_DIR="../${CMAKE_INSTALL_LIBDIR}/proctex")

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME base_test
    SOURCES atomic_file_test.cpp child_process_test.cpp companion_files_test.cpp cpu_test.cpp hash_test.cpp page_buffer_test.cpp
      parallel_test.cpp
    LIBS proctex::base)
endif()
