# Compiler settings shared by every proctex target.
#
# -ffp-contract=off: the scalar reference and every SIMD build of a kernel must give the same
# bits, so the compiler may not fuse a*b+c into an FMA in one build and not in another.
# No -march=native: the shipped binary runs anywhere x86-64; AVX2 and AVX-512 kernels are compiled
# separately (proctex_isa_flags) and chosen at run time.
# -fno-semantic-interposition: with -fPIC (the libraries also link into the Python module) GCC
# would otherwise assume any exported function may be replaced at load time and stop inlining
# it; nothing in proctex is meant to be interposed.
# -Wno-restrict: GCC 12 reports std::string concatenation ("literal" + std::string) as
# overlapping memcpy at -O2 and above, a false positive (GCC bug 105651).
# These flags are the build's own (BUILD_INTERFACE): a program using the installed package keeps
# its own warnings and floating-point settings; it only needs C++20 and the include directory.
add_library(proctex_options INTERFACE)
target_compile_options(proctex_options INTERFACE $<BUILD_INTERFACE:
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  -ffp-contract=off -fno-math-errno -fno-trapping-math
  $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>>)
target_compile_features(proctex_options INTERFACE cxx_std_20)
target_include_directories(proctex_options INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# Flags for the per-instruction-set kernel builds. -O3 (as release) even in debug builds: at -O0 those objects
# would emit their own weak copies of small std:: helpers (std::max, std::sqrt), and the linker
# could pick an AVX copy for baseline code (scripts/check-kernel-symbols tests this).
set(PROCTEX_ISA_FLAGS_generic "")
set(PROCTEX_ISA_FLAGS_avx2 -O3 -mavx2 -mfma -mbmi2 -mf16c -mprefer-vector-width=256)
set(PROCTEX_ISA_FLAGS_avx512 -O3 -mavx512f -mavx512dq -mavx512bw -mavx512vl -mavx512vbmi -mavx2 -mfma -mbmi2
    -mprefer-vector-width=512)
