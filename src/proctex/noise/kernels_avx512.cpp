// The batched noise kernels compiled for the avx512 instruction set (flags in CMakeLists.txt).
#define PROCTEX_ISA_NAMESPACE isa_avx512
#define PROCTEX_ISA_AVX512 1
#include "proctex/noise/detail/kernels_isa.inc"
