add_library(proctex_base
  atomic_file.cpp
  diagnostic.cpp
  cpu.cpp
  child_process.cpp
  page_buffer.cpp
  parallel.cpp)
add_library(proctex::base ALIAS proctex_base)
target_link_libraries(proctex_base PUBLIC proctex_options TBB::tbb)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME base_test
    SOURCES atomic_file_test.cpp child_process_test.cpp cpu_test.cpp hash_test.cpp page_buffer_test.cpp
      parallel_test.cpp
    LIBS proctex::base)
endif()
