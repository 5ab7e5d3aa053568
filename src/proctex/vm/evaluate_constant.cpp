#include "proctex/vm/evaluate_constant.h"

#include <vector>

#include "proctex/base/error.h"
#include "proctex/vm/detail/noise_binding.h"
#include "proctex/vm/detail/scalar_ops.h"

namespace proctex::vm {

bool evaluate_constant(const ir::Program& program, const ir::Instruction& instruction,
                       std::span<const std::uint32_t> src, std::span<std::uint32_t> dst) {
  if (src.size() != instruction.src.size() || dst.size() != instruction.dst.size()) return false;
  switch (instruction.op) {
    case ir::Op::Const:
      if (dst.size() != 1) return false;
      dst[0] = instruction.imm;
      return true;
    case ir::Op::Noise: {
      if (instruction.imm >= program.noise_sites.size()) return false;
      const ir::NoiseSite& site = program.noise_sites[instruction.imm];
      if (site.dims < 1 || site.dims > 4 || src.size() != site.source_count() ||
          dst.size() != site.destination_count())
        return false;
      try {
        const noise::Noise noise(detail::noise_spec(site, detail::noise_config(site, src.data())),
                                 site.dims);
        detail::noise_point(noise, site, src.data(), dst.data());
      } catch (const UserError&) {
        return false;
      }
      return true;
    }
    case ir::Op::Spline: {
      const std::uint32_t k = instruction.imm;
      if ((k != 1 && k != 3 && k != 4) || src.empty() || (src.size() - 1) % k != 0 ||
          (src.size() - 1) / k < 4 || dst.size() != k)
        return false;
      std::vector<float> knots;
      detail::spline_point(k, src.data(), src.size(), dst.data(), knots);
      return true;
    }
    default: {
      const detail::LaneOp lane = detail::lane_op(instruction.op);
      if (!lane.function || src.size() != lane.arity || dst.size() != 1) return false;
      dst[0] = lane.function(src.data());
      return true;
    }
  }
}

}  // namespace proctex::vm
