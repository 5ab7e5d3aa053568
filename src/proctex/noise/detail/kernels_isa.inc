// Included by kernels_<isa>.cpp with PROCTEX_ISA_NAMESPACE defined; see kernels.h.
#include "proctex/noise/detail/evaluate_block.h"
#include "proctex/noise/detail/kernels.h"

namespace proctex::noise::detail::PROCTEX_ISA_NAMESPACE {

void evaluate(const NoiseImpl& impl, std::size_t count, const float* const* coords, float* out,
              float* const* gradient) {
  switch (impl.dims) {
    case 1:
      return evaluate_batch<1>(impl, count, coords, out, gradient);
    case 2:
      return evaluate_batch<2>(impl, count, coords, out, gradient);
    case 3:
      return evaluate_batch<3>(impl, count, coords, out, gradient);
    case 4:
      return evaluate_batch<4>(impl, count, coords, out, gradient);
  }
}

}  // namespace proctex::noise::detail::PROCTEX_ISA_NAMESPACE
