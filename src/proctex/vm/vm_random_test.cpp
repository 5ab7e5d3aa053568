// Random structured programs (ops over float, int and bool registers, nested masked if-blocks
// and loops with per-lane trip counts): both executors, every batch size, marked and unmarked,
// and every instruction set give the same bits.
#include <gtest/gtest.h>

#include "proctex/base/cpu.h"
#include "proctex/vm/detail/scalar_ops.h"
#include "proctex/vm/vm_test_util.h"

namespace proctex::vm::test {
namespace {

class RandomProgram {
 public:
  explicit RandomProgram(std::uint32_t seed) : rng_(seed) {
    for (int c = 0; c < 3; ++c) floats_.push_back(b_.input("P", c));
    floats_.push_back(b_.input("uv", 0));
    floats_.push_back(b_.constant(0.75f));
    floats_.push_back(b_.param("gain", 1.5f));
    ints_.push_back(b_.op(Op::FToI, {b_.op(Op::FMul, {floats_[0], b_.constant(5.0f)})}));
    ints_.push_back(b_.constant_int(3));
    bools_.push_back(b_.op(Op::FLt, {floats_[1], floats_[2]}));
    const Reg all = b_.constant_bool(true);
    block(all, 0);
    b_.color({floats_[floats_.size() - 1], floats_[floats_.size() / 2],
              b_.op(Op::IToF, {ints_.back()}), b_.op(Op::BToF, {bools_.back()})});
  }
  const ir::Program& program() const { return b_.p; }
  ir::Program marked() const { return b_.uniform_marked(); }

 private:
  Reg pick(const std::vector<Reg>& pool) { return pool[next() % pool.size()]; }
  Reg pick_of(char type) {
    return type == 'i' ? pick(ints_) : type == 'b' ? pick(bools_) : pick(floats_);
  }
  std::vector<Reg>& pool_of(char type) {
    return type == 'i' ? ints_ : type == 'b' ? bools_ : floats_;
  }

  // Emits ops under `mask`: new values go to fresh registers; existing ones are updated only
  // through sel with the mask, as the front end writes variables inside an if.
  void block(Reg mask, int depth) {
    static const std::vector<Op> ops = [] {
      std::vector<Op> all;
      for (int i = 0; i < ir::kOpCount; ++i) {
        const Op op = static_cast<Op>(i);
        if (detail::lane_op(op).function && op != Op::Mov && op != Op::Sel) all.push_back(op);
      }
      return all;
    }();
    const int length = 6 + static_cast<int>(next() % 10);
    for (int k = 0; k < length; ++k) {
      const std::uint32_t choice = next() % 10;
      if (choice == 1 && depth < 2) {
        loop(mask, depth);
        continue;
      }
      if (choice == 0 && depth < 3) {
        const Reg inner = b_.op(Op::BAnd, {mask, pick(bools_)});
        const auto end = b_.p.add_label();
        b_.p.emit(Op::BranchNone, {}, {inner}, end);
        block(inner, depth + 1);
        b_.p.emit(Op::Label, {}, {}, end);
        continue;
      }
      const Op op = ops[next() % ops.size()];
      const auto& info = ir::op_info(op);
      std::vector<Reg> src;
      for (char t : info.src_types) src.push_back(pick_of(t));
      const Reg value = b_.op(op, src);
      const char t = info.dst_types[0];
      std::vector<Reg>& pool = pool_of(t);
      if (depth > 0 && next() % 2 == 0) {
        const Reg target = pool[next() % pool.size()];
        b_.assign(Op::Sel, target, {mask, value, target});
      } else if (depth == 0) {
        pool.push_back(value);
      }
    }
  }

  // for (i = 0; i < n; ++i) { block } with a per-lane trip count n in [0, 4]: the body's
  // updates of outer registers are carried around the loop under the loop's mask.
  void loop(Reg mask, int depth) {
    const Reg n = b_.op(Op::IAnd, {pick(ints_), b_.constant_int(3)});
    const Reg i = b_.constant_int(0);
    const Reg active = b_.op(Op::BAnd, {mask, b_.constant_bool(true)});
    const auto id = b_.p.add_loop();
    const auto top = b_.p.add_label(), exit = b_.p.add_label();
    b_.p.emit(Op::LoopBegin, {}, {}, id);
    b_.p.emit(Op::Label, {}, {}, top);
    b_.p.emit(Op::LoopTick, {}, {}, id);
    b_.assign(Op::BAnd, active, {active, b_.op(Op::ILe, {i, n})});
    b_.p.emit(Op::BranchNone, {}, {active}, exit);
    block(active, depth + 1);
    b_.assign(Op::Sel, i, {active, b_.op(Op::IAdd, {i, b_.constant_int(1)}), i});
    b_.p.emit(Op::Jump, {}, {}, top);
    b_.p.emit(Op::Label, {}, {}, exit);
  }

  std::uint32_t next() { return static_cast<std::uint32_t>(rng_()); }
  std::mt19937 rng_;
  Builder b_;
  std::vector<Reg> floats_, ints_, bools_;
};

TEST(VmExec, RandomProgramsBatchedEqualsScalar) {
  Inputs in(600, 21);
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const RandomProgram random(seed);
    const Executable marked(random.marked()), unmarked(random.program());
    const ParameterValues pm(marked), pu(unmarked);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Outputs reference = run_both(marked, pm, in, 600);
    expect_same_bits(run_both(unmarked, pu, in, 600), reference, "unmarked");
    for (std::size_t size : {1, 3, 257}) {
      const Outputs part = run_with<BatchExecutor>(marked, pm, in, size);
      for (std::size_t i = 0; i < size; ++i)
        for (int c = 0; c < 4; ++c)
          ASSERT_EQ(bits(part.color[c][i]), bits(reference.color[c][i])) << size << " " << i;
    }
  }
}

// The plain x86-64 loops and the AVX2 ones give the same bits on whole programs.
TEST(VmExec, InstructionSetsAgree) {
  Inputs in(700, 17);
  for (std::uint32_t seed = 100; seed < 110; ++seed) {
    const RandomProgram random(seed);
    set_active_isa(Isa::Generic);
    const Executable generic(random.marked());
    set_active_isa(detect_isa());
    const Executable best(random.marked());
    const ParameterValues pg(generic), pb(best);
    expect_same_bits(run_with<BatchExecutor>(generic, pg, in, 700),
                     run_with<BatchExecutor>(best, pb, in, 700), "isa");
  }
}

}  // namespace
}  // namespace proctex::vm::test
