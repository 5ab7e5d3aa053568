#include "proctex/lang/detail/const_eval.h"

#include <span>

#include "proctex/lang/detail/lowering.h"

namespace proctex::lang::detail {

std::optional<std::vector<std::uint32_t>> evaluate_constant(const Expr& e, const ir::ConstantEvaluator& evaluate) {
  if (e.type.is_error()) return std::nullopt;
  ir::Program scratch;
  Lowerer lower(scratch, evaluate);
  Value v;
  try {
    v = lower.expr(e);
  } catch (const ProgramTooLarge&) {
    return std::nullopt;
  }
  lower.finish();
  std::vector<std::uint32_t> regs(scratch.regs.size(), 0);
  std::vector<std::uint32_t> src;
  for (const ir::Instruction& in : scratch.code) {
    if (in.dst.size() != 1) return std::nullopt;
    src.clear();
    for (Reg r : in.src) src.push_back(regs[r]);
    if (!evaluate(scratch, in, src, std::span(&regs[in.dst[0]], 1))) return std::nullopt;
  }
  std::vector<std::uint32_t> out;
  for (Reg r : v.regs) out.push_back(regs[r]);
  return out;
}

}  // namespace proctex::lang::detail
