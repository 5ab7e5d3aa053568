#include "proctex/vm/detail/register_analysis.h"

#include <cstddef>

namespace proctex::vm::detail {
namespace {

bool is_jump(ir::Op op) {
  return op == ir::Op::Jump || op == ir::Op::BranchNone || op == ir::Op::BranchAny;
}

// A set of registers.
class RegSet {
 public:
  RegSet(std::size_t size, bool full) : words_((size + 63) / 64, full ? ~0ull : 0ull) {}
  bool contains(ir::Reg r) const { return (words_[r / 64] >> (r % 64)) & 1u; }
  void insert(ir::Reg r) { words_[r / 64] |= 1ull << (r % 64); }
  void intersect(const RegSet& other) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] &= other.words_[i];
  }
  bool operator==(const RegSet&) const = default;

 private:
  std::vector<std::uint64_t> words_;
};

struct Block {
  std::size_t begin, end;        // pcs [begin, end)
  std::vector<std::size_t> next;  // successor blocks
};

std::vector<Block> basic_blocks(const ir::Program& program,
                                const std::vector<std::uint32_t>& label_pc) {
  const std::size_t n = program.code.size();
  std::vector<std::size_t> block_of(n + 1, 0);
  std::vector<bool> leader(n + 1, false);
  leader[0] = true;
  for (std::size_t pc = 0; pc < n; ++pc) {
    const ir::Instruction& in = program.code[pc];
    if (in.op == ir::Op::Label) leader[pc] = true;
    if (is_jump(in.op)) leader[pc + 1] = true;
  }
  std::vector<Block> blocks;
  for (std::size_t pc = 0; pc < n; ++pc) {
    if (leader[pc]) blocks.push_back({pc, pc, {}});
    block_of[pc] = blocks.size() - 1;
    blocks.back().end = pc + 1;
  }
  for (Block& b : blocks) {
    const ir::Instruction& last = program.code[b.end - 1];
    if (is_jump(last.op)) b.next.push_back(block_of[label_pc[last.imm]]);
    if (last.op != ir::Op::Jump && b.end < n) b.next.push_back(block_of[b.end]);
  }
  return blocks;
}

}  // namespace

std::vector<std::uint8_t> effective_uniform(const ir::Program& program) {
  std::vector<std::uint8_t> uniform(program.regs.size());
  for (std::size_t r = 0; r < program.regs.size(); ++r) uniform[r] = program.regs[r].uniform;
  for (const ir::InputBinding& input : program.inputs) {
    const ir::InputInfo* info = ir::find_input(input.name);
    if (!info || info->varying) uniform[input.reg] = 0;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const ir::Instruction& in : program.code) {
      bool all = true;
      for (ir::Reg r : in.dst) all = all && uniform[r];
      for (ir::Reg r : in.src) all = all && uniform[r];
      if (all) continue;
      for (ir::Reg r : in.dst) {
        if (uniform[r]) {
          uniform[r] = 0;
          changed = true;
        }
      }
    }
  }
  return uniform;
}

std::vector<ir::Reg> maybe_read_unassigned(const ir::Program& program,
                                           const std::vector<std::uint32_t>& label_pc) {
  const std::size_t regs = program.regs.size();
  const std::vector<Block> blocks = basic_blocks(program, label_pc);
  RegSet entry(regs, false);
  for (const ir::InputBinding& input : program.inputs) entry.insert(input.reg);
  for (const ir::Parameter& param : program.params)
    for (ir::Reg r : param.regs) entry.insert(r);

  // Definitely assigned on entry to each block: the intersection over its predecessors,
  // iterated from "everything" down to the fixed point.
  std::vector<RegSet> in(blocks.size(), RegSet(regs, true));
  if (!blocks.empty()) in[0] = entry;
  auto out_of = [&](std::size_t b) {
    RegSet out = in[b];
    for (std::size_t pc = blocks[b].begin; pc < blocks[b].end; ++pc)
      for (ir::Reg r : program.code[pc].dst) out.insert(r);
    return out;
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<RegSet> next(blocks.size(), RegSet(regs, true));
    if (!blocks.empty()) next[0] = entry;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const RegSet out = out_of(b);
      for (std::size_t s : blocks[b].next) next[s].intersect(out);
    }
    if (!(next == in)) {
      in = std::move(next);
      changed = true;
    }
  }

  std::vector<bool> flagged(regs, false);
  std::vector<ir::Reg> result;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    RegSet assigned = in[b];
    for (std::size_t pc = blocks[b].begin; pc < blocks[b].end; ++pc) {
      const ir::Instruction& instruction = program.code[pc];
      for (ir::Reg r : instruction.src) {
        if (!assigned.contains(r) && !flagged[r]) {
          flagged[r] = true;
          result.push_back(r);
        }
      }
      for (ir::Reg r : instruction.dst) assigned.insert(r);
    }
  }
  // Outputs and the discard register are read after the last instruction.
  // (Only the last block can fall off the end; a program without code ends at the entry.)
  RegSet at_end = entry;
  bool reached_end = blocks.empty();
  if (!blocks.empty() && program.code.back().op != ir::Op::Jump) {
    at_end = out_of(blocks.size() - 1);
    reached_end = true;
  }
  std::vector<ir::Reg> read_at_end;
  for (const ir::Output& output : program.outputs)
    for (ir::Reg r : output.regs) read_at_end.push_back(r);
  if (program.discard) read_at_end.push_back(*program.discard);
  for (ir::Reg r : read_at_end) {
    if ((!reached_end || !at_end.contains(r)) && !flagged[r]) {
      flagged[r] = true;
      result.push_back(r);
    }
  }
  return result;
}

}  // namespace proctex::vm::detail
