# Benchmarks (Google Benchmark). Baselines are measured in the same binary: libnoise (Debian
# libnoise-dev) for the noise library.
find_package(benchmark REQUIRED)
find_library(LIBNOISE_LIBRARY noise REQUIRED)
find_path(LIBNOISE_INCLUDE_DIR libnoise/noise.h REQUIRED)

add_executable(noise_bench noise_bench.cpp)
target_include_directories(noise_bench SYSTEM PRIVATE ${LIBNOISE_INCLUDE_DIR}/libnoise)
target_link_libraries(noise_bench PRIVATE proctex::noise benchmark::benchmark ${LIBNOISE_LIBRARY}
  proctex_options)

# The PTL VM's cost per lane-instruction (no baseline).
add_executable(vm_bench vm_bench.cpp)
target_link_libraries(vm_bench PRIVATE proctex::vm benchmark::benchmark proctex_options)
