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

# PTL textures through the VM against the same textures written by hand on the noise library.
add_executable(ptl_bench ptl_bench.cpp)
target_link_libraries(ptl_bench PRIVATE proctex::texture benchmark::benchmark proctex_options)
target_compile_definitions(ptl_bench PRIVATE PROCTEX_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/textures")

# Reaction-diffusion against the machine's copy bandwidth; the NumPy baseline is rd_numpy.py.
add_executable(rd_bench rd_bench.cpp)
target_link_libraries(rd_bench PRIVATE proctex::rd benchmark::benchmark proctex_options)

# Baking into a mesh's UV atlas against baking over a grid (texture/atlas.h).
add_executable(atlas_bench atlas_bench.cpp)
target_link_libraries(atlas_bench PRIVATE proctex::texture benchmark::benchmark proctex_options)
target_compile_definitions(atlas_bench PRIVATE PROCTEX_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/textures")

# The surface pipeline (placement, relaxation, cells) and reaction-diffusion on its cells
# against the grid solver, in the same run; the SciPy baseline is rd_surface_scipy.py.
add_executable(surface_bench surface_bench.cpp)
target_link_libraries(surface_bench PRIVATE proctex::rd proctex::surface proctex_options)

# proctex's noise against FastNoise2, when its install prefix is given (not a Debian package:
# ../shared/tools/build-fastnoise2 builds it). Skipped otherwise, with a note.
set(PROCTEX_FASTNOISE2_ROOT "" CACHE PATH "FastNoise2 install prefix (include/, lib/libFastNoise.a) for bench/fastnoise2_bench")
if(PROCTEX_FASTNOISE2_ROOT)
  find_library(FASTNOISE2_LIBRARY FastNoise PATHS "${PROCTEX_FASTNOISE2_ROOT}/lib" NO_DEFAULT_PATH REQUIRED)
  add_executable(fastnoise2_bench fastnoise2_bench.cpp)
  target_include_directories(fastnoise2_bench SYSTEM PRIVATE "${PROCTEX_FASTNOISE2_ROOT}/include")
  target_compile_definitions(fastnoise2_bench PRIVATE FASTNOISE_STATIC_LIB)
  target_link_libraries(fastnoise2_bench PRIVATE proctex::noise benchmark::benchmark ${FASTNOISE2_LIBRARY}
    proctex_options)
else()
  message(STATUS "bench: no FastNoise2 baseline (give -DPROCTEX_FASTNOISE2_ROOT=$(../shared/tools/build-fastnoise2))")
endif()

# The libnoise baseline of the end-to-end command benchmark (bench/commands/run).
add_executable(libnoise_slice commands/libnoise_slice.cpp)
target_include_directories(libnoise_slice SYSTEM PRIVATE ${LIBNOISE_INCLUDE_DIR}/libnoise)
target_link_libraries(libnoise_slice PRIVATE ${LIBNOISE_LIBRARY} proctex_options)

add_executable(surface_inputs_bench surface_inputs_bench.cpp)
target_link_libraries(surface_inputs_bench PRIVATE proctex::surface proctex::mesh proctex_options)
