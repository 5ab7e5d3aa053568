#include "proctex/vm/detail/register_analysis.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <functional>
#include <queue>

#include "proctex/vm/detail/decoded.h"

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
  void unite(const RegSet& other) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] |= other.words_[i];
  }
  // this = uses | (this & ~defs)
  void transfer(const RegSet& uses, const RegSet& defs) {
    for (std::size_t i = 0; i < words_.size(); ++i)
      words_[i] = uses.words_[i] | (words_[i] & ~defs.words_[i]);
  }
  template <typename F>
  void for_each(F f) const {
    for (std::size_t i = 0; i < words_.size(); ++i)
      for (std::uint64_t w = words_[i]; w; w &= w - 1)
        f(static_cast<ir::Reg>(i * 64 + static_cast<std::size_t>(std::countr_zero(w))));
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
  for (const ir::FieldBinding& field : program.fields) uniform[field.reg] = 0;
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
  for (const ir::FieldBinding& field : program.fields) entry.insert(field.reg);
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

std::vector<std::uint32_t> assign_planes(const ir::Program& program,
                                         const std::vector<std::uint32_t>& label_pc,
                                         const std::vector<std::uint8_t>& needs_plane,
                                         const std::vector<ir::Reg>& loaded,
                                         std::uint32_t* plane_count) {
  const std::size_t regs = program.regs.size(), n = program.code.size();
  const std::vector<Block> blocks = basic_blocks(program, label_pc);

  // Liveness, backwards: live_in = uses | (live_out & ~defs), live_out = union of successors'
  // live_in, and at the end the outputs and the discard register.
  RegSet live_at_end(regs, false);
  for (const ir::Output& output : program.outputs)
    for (ir::Reg r : output.regs) live_at_end.insert(r);
  if (program.discard) live_at_end.insert(*program.discard);
  std::vector<RegSet> uses(blocks.size(), RegSet(regs, false)), defs = uses;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (std::size_t pc = blocks[b].begin; pc < blocks[b].end; ++pc) {
      for (ir::Reg r : program.code[pc].src)
        if (!defs[b].contains(r)) uses[b].insert(r);
      for (ir::Reg r : program.code[pc].dst) defs[b].insert(r);
    }
  }
  auto falls_off_end = [&](std::size_t b) {
    return blocks[b].end == n && program.code[n - 1].op != ir::Op::Jump;
  };
  std::vector<RegSet> live_in(blocks.size(), RegSet(regs, false)), live_out = live_in;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t b = blocks.size(); b-- > 0;) {
      RegSet out = falls_off_end(b) ? live_at_end : RegSet(regs, false);
      for (std::size_t next : blocks[b].next) out.unite(live_in[next]);
      RegSet in = out;
      in.transfer(uses[b], defs[b]);
      if (!(in == live_in[b]) || !(out == live_out[b])) {
        live_in[b] = std::move(in);
        live_out[b] = std::move(out);
        changed = true;
      }
    }
  }

  // The hull of the positions where each register is live, written or read: position 0 is
  // the loading before the first instruction, pc + 1 the instruction at pc, n + 1 the outputs.
  constexpr std::size_t kNever = ~std::size_t{0};
  std::vector<std::size_t> first(regs, kNever), last(regs, 0);
  auto touch = [&](ir::Reg r, std::size_t position) {
    first[r] = std::min(first[r], position);
    last[r] = std::max(last[r], position);
  };
  for (ir::Reg r : loaded) touch(r, 0);
  for (std::size_t pc = 0; pc < n; ++pc) {
    for (ir::Reg r : program.code[pc].src) touch(r, pc + 1);
    for (ir::Reg r : program.code[pc].dst) touch(r, pc + 1);
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    live_in[b].for_each([&](ir::Reg r) { touch(r, blocks[b].begin + 1); });
    live_out[b].for_each([&](ir::Reg r) { touch(r, blocks[b].end); });
  }
  live_at_end.for_each([&](ir::Reg r) { touch(r, n + 1); });

  // Linear scan over the hulls: a register takes a plane whose last holder's hull ended before
  // its own begins.
  std::vector<ir::Reg> order;
  for (std::size_t r = 0; r < regs; ++r)
    if (needs_plane[r]) order.push_back(static_cast<ir::Reg>(r));
  for (ir::Reg r : order)
    if (first[r] == kNever) first[r] = last[r] = 0;  // never touched: any plane will do
  std::stable_sort(order.begin(), order.end(),
                   [&](ir::Reg a, ir::Reg b) { return first[a] < first[b]; });
  using Busy = std::pair<std::size_t, std::uint32_t>;  // (hull end, plane)
  std::priority_queue<Busy, std::vector<Busy>, std::greater<>> busy;
  std::vector<std::uint32_t> free_planes;
  std::vector<std::uint32_t> plane(regs, kNoPlane);
  *plane_count = 0;
  for (ir::Reg r : order) {
    while (!busy.empty() && busy.top().first < first[r]) {
      free_planes.push_back(busy.top().second);
      busy.pop();
    }
    if (free_planes.empty()) {
      plane[r] = (*plane_count)++;
    } else {
      plane[r] = free_planes.back();
      free_planes.pop_back();
    }
    busy.push({last[r], plane[r]});
  }
  return plane;
}

}  // namespace proctex::vm::detail
