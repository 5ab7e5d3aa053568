#pragma once
// Entry points of the batched kernels, one per instruction set; each is the same source
// (kernels_isa.inc) compiled with different flags.
#include <cstddef>

#include "proctex/noise/detail/noise_impl.h"

namespace proctex::noise::detail {

using BatchKernel = void (*)(const NoiseImpl&, std::size_t, const float* const*, float*,
                             float* const*);

namespace isa_generic {
void evaluate(const NoiseImpl&, std::size_t, const float* const*, float*, float* const*);
}
namespace isa_avx2 {
void evaluate(const NoiseImpl&, std::size_t, const float* const*, float*, float* const*);
}
namespace isa_avx512 {
void evaluate(const NoiseImpl&, std::size_t, const float* const*, float*, float* const*);
}

}  // namespace proctex::noise::detail
