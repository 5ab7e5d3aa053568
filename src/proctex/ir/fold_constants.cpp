#include <optional>
#include <vector>

#include "proctex/ir/passes.h"

namespace proctex::ir {

namespace {

std::vector<int> count_writes(const Program& program) {
  std::vector<int> writes(program.regs.size(), 0);
  for (const Instruction& in : program.code)
    for (Reg reg : in.dst) ++writes[reg];
  // Inputs, fields and parameters are written by the executor before the first instruction.
  for (const InputBinding& input : program.inputs) writes[input.reg] += 2;
  for (const FieldBinding& field : program.fields) writes[field.reg] += 2;
  for (const Parameter& param : program.params)
    for (Reg reg : param.regs) writes[reg] += 2;
  return writes;
}

}  // namespace

int fold_constants(Program& program, const ConstantEvaluator& evaluate) {
  const std::vector<int> writes = count_writes(program);
  std::vector<std::optional<std::uint32_t>> known(program.regs.size());
  std::vector<Instruction> code;
  code.reserve(program.code.size());
  int rewritten = 0;
  std::vector<std::uint32_t> src, dst;
  for (Instruction& in : program.code) {
    const OpInfo& info = op_info(in.op);
    if (in.op == Op::Const) {
      if (writes[in.dst[0]] == 1) known[in.dst[0]] = in.imm;
      code.push_back(std::move(in));
      continue;
    }
    if (in.op == Op::BranchNone || in.op == Op::BranchAny) {
      if (const auto mask = known[in.src[0]]) {
        ++rewritten;
        // br_none jumps when the mask is false on every lane, br_any when it is true on one.
        const bool jumps = in.op == Op::BranchNone ? *mask == 0 : *mask != 0;
        if (jumps) code.push_back(Instruction{Op::Jump, {}, {}, in.imm, in.loc});
        continue;
      }
      code.push_back(std::move(in));
      continue;
    }
    bool foldable = (info.flags & kPure) != 0 && !in.dst.empty();
    for (Reg reg : in.dst) foldable = foldable && writes[reg] == 1;
    src.clear();
    for (Reg reg : in.src) {
      if (!foldable) break;
      if (!known[reg]) foldable = false;
      else src.push_back(*known[reg]);
    }
    if (foldable) {
      dst.assign(in.dst.size(), 0);
      if (evaluate(program, in, src, dst)) {
        ++rewritten;
        for (std::size_t i = 0; i < in.dst.size(); ++i) {
          known[in.dst[i]] = dst[i];
          code.push_back(Instruction{Op::Const, {in.dst[i]}, {}, dst[i], in.loc});
        }
        continue;
      }
    }
    // A `sel` on a known mask is a move of the chosen operand.
    if (in.op == Op::Sel && known[in.src[0]]) {
      ++rewritten;
      const Reg chosen = *known[in.src[0]] ? in.src[1] : in.src[2];
      if (chosen == in.dst[0]) continue;  // x = sel m, y, x with m false: nothing to do
      code.push_back(Instruction{Op::Mov, {in.dst[0]}, {chosen}, 0, in.loc});
      continue;
    }
    code.push_back(std::move(in));
  }
  program.code = std::move(code);
  return rewritten;
}

}  // namespace proctex::ir
