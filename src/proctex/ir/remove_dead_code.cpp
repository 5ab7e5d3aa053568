#include <vector>

#include "proctex/ir/passes.h"

namespace proctex::ir {

namespace {

bool is_jump(Op op) { return op == Op::Jump || op == Op::BranchNone || op == Op::BranchAny; }

std::vector<int> count_label_uses(const Program& program) {
  std::vector<int> uses(program.label_count, 0);
  for (const Instruction& in : program.code)
    if (is_jump(in.op)) ++uses[in.imm];
  return uses;
}

// Code after `jmp` that no label makes reachable, and jumps to the very next label.
int remove_unreachable(Program& program) {
  const std::vector<int> uses = count_label_uses(program);
  std::vector<Instruction> code;
  code.reserve(program.code.size());
  bool reachable = true;
  int removed = 0;
  for (Instruction& in : program.code) {
    if (in.op == Op::Label && uses[in.imm] > 0) reachable = true;
    if (!reachable) {
      ++removed;
      continue;
    }
    if (in.op == Op::Jump) reachable = false;
    code.push_back(std::move(in));
  }
  // A jump (conditional or not) to a label that follows it with only labels in between.
  std::vector<bool> drop(code.size(), false);
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (!is_jump(code[i].op)) continue;
    for (std::size_t j = i + 1; j < code.size() && code[j].op == Op::Label; ++j)
      if (code[j].imm == code[i].imm) {
        drop[i] = true;
        break;
      }
  }
  std::vector<Instruction> kept;
  kept.reserve(code.size());
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (drop[i]) ++removed;
    else kept.push_back(std::move(code[i]));
  }
  program.code = std::move(kept);
  // Labels nothing jumps to any more.
  const std::vector<int> now_used = count_label_uses(program);
  std::erase_if(program.code, [&](const Instruction& in) {
    const bool unused = in.op == Op::Label && now_used[in.imm] == 0;
    removed += unused;
    return unused;
  });
  return removed;
}

// Pure instructions none of whose results is read anywhere.
int remove_unused(Program& program) {
  int removed = 0;
  for (;;) {
    std::vector<bool> read(program.regs.size(), false);
    for (const Instruction& in : program.code)
      for (Reg reg : in.src) read[reg] = true;
    for (const Output& output : program.outputs)
      for (Reg reg : output.regs) read[reg] = true;
    if (program.discard) read[*program.discard] = true;
    const std::size_t before = program.code.size();
    std::erase_if(program.code, [&](const Instruction& in) {
      if (!(op_info(in.op).flags & kPure) || in.dst.empty()) return false;
      for (Reg reg : in.dst)
        if (read[reg]) return false;
      return true;
    });
    const std::size_t gone = before - program.code.size();
    if (gone == 0) return removed;
    removed += static_cast<int>(gone);
  }
}

}  // namespace

int remove_dead_code(Program& program) {
  int removed = 0;
  for (;;) {
    const int step = remove_unreachable(program) + remove_unused(program);
    if (step == 0) return removed;
    removed += step;
  }
}

}  // namespace proctex::ir
