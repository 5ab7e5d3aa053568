// Executing whole programs: control flow under masks, loops and their budget, discard,
// derivatives on quads, inputs, parameters and outputs, uniform and varying paths, and results
// that do not depend on batch size, splitting, marks or threads.
#include <gtest/gtest.h>

#include <thread>

#include "proctex/base/error.h"
#include "proctex/vm/detail/decoded.h"
#include "proctex/vm/detail/scalar_ops.h"
#include "proctex/vm/vm_test_util.h"

namespace proctex::vm::test {
namespace {

ExecOptions budget(std::uint64_t max_iterations) {
  ExecOptions options;
  options.max_iterations = max_iterations;
  return options;
}

// if (P.x < 0) y = P.x * P.x; else y = P.x + 10;  (y starts at 1)
ir::Program if_else_program() {
  Builder b;
  const Reg x = b.input("P", 0);
  const Reg m = b.op(Op::FLt, {x, b.constant(0.0f)});
  const Reg y = b.constant(1.0f);
  const auto skip_then = b.p.add_label(), end = b.p.add_label();
  b.p.emit(Op::BranchNone, {}, {m}, skip_then);
  b.assign(Op::Sel, y, {m, b.op(Op::FMul, {x, x}), y});
  b.p.emit(Op::Label, {}, {}, skip_then);
  const Reg not_m = b.op(Op::BNot, {m});
  b.p.emit(Op::BranchNone, {}, {not_m}, end);
  b.assign(Op::Sel, y, {not_m, b.op(Op::FAdd, {x, b.constant(10.0f)}), y});
  b.p.emit(Op::Label, {}, {}, end);
  b.color({y, y, y});
  return b.uniform_marked();
}

// A loop with a per-lane trip count and a break:
//   for (i = 0; i < int(|P.x| * 3); ++i) { acc += sin(float(i)) * P.y; if (acc > 2) break; }
ir::Program loop_program(std::uint32_t tick_line = 0) {
  Builder b;
  b.p.source_name = "loop.ptl";
  const Reg x = b.input("P", 0), py = b.input("P", 1);
  const Reg n = b.op(Op::FToI, {b.op(Op::FMul, {b.op(Op::FAbs, {x}), b.constant(3.0f)})});
  const Reg i = b.constant_int(0);
  const Reg acc = b.constant(0.0f);
  const Reg active = b.constant_bool(true);
  const Reg one = b.constant_int(1);
  const auto loop = b.p.add_loop();
  const auto top = b.p.add_label(), exit = b.p.add_label();
  b.p.emit(Op::LoopBegin, {}, {}, loop);
  b.p.emit(Op::Label, {}, {}, top);
  b.p.emit(Op::LoopTick, {}, {}, loop, SourceLoc{tick_line, 3});
  b.assign(Op::BAnd, active, {active, b.op(Op::ILt, {i, n})});
  b.p.emit(Op::BranchNone, {}, {active}, exit);
  const Reg term = b.op(Op::FMul, {b.op(Op::Sin, {b.op(Op::IToF, {i})}), py});
  b.assign(Op::Sel, acc, {active, b.op(Op::FAdd, {acc, term}), acc});
  b.assign(Op::Sel, i, {active, b.op(Op::IAdd, {i, one}), i});
  b.assign(Op::BAndNot, active, {active, b.op(Op::FGt, {acc, b.constant(2.0f)})});
  b.p.emit(Op::Jump, {}, {}, top);
  b.p.emit(Op::Label, {}, {}, exit);
  b.color({acc, b.op(Op::IToF, {i}), b.constant(0.0f)});
  return b.uniform_marked();
}

// Expected value of loop_program at one point, computed directly.
std::pair<float, float> loop_reference(float x, float y) {
  const std::int32_t n = detail::lane::ftoi(std::fabs(x) * 3.0f);
  float acc = 0.0f;
  std::int32_t i = 0;
  for (; i < n; ++i) {
    acc = acc + std::sin(static_cast<float>(i)) * y;
    if (acc > 2.0f) {
      ++i;
      break;
    }
  }
  return {acc, static_cast<float>(i)};
}

TEST(VmExec, IfElseUnderMasks) {
  const Executable exe(if_else_program());
  const ParameterValues params(exe);
  Inputs in(300);
  const Outputs out = run_both(exe, params, in, 300);
  for (std::size_t i = 0; i < 300; ++i) {
    const float x = in.P[0][i];
    EXPECT_EQ(out.color[0][i], x < 0.0f ? x * x : x + 10.0f) << i;
    EXPECT_EQ(out.color[3][i], 1.0f);  // vec3 colour: alpha 1
    EXPECT_EQ(out.opacity[i], 1.0f);
  }
}

TEST(VmExec, BranchNoLaneTakesIsSkippedAndAllLanesTakeWorks) {
  const Executable exe(if_else_program());
  const ParameterValues params(exe);
  for (float sign : {-1.0f, 1.0f}) {
    Inputs in(64, 5, 0.5f, 2.0f);
    for (float& v : in.P[0]) v *= sign;
    const Outputs out = run_both(exe, params, in, 64);
    for (std::size_t i = 0; i < 64; ++i) {
      const float x = in.P[0][i];
      EXPECT_EQ(out.color[0][i], x < 0.0f ? x * x : x + 10.0f);
    }
  }
}

TEST(VmExec, LoopWithPerLaneTripCountsAndBreak) {
  const Executable exe(loop_program());
  const ParameterValues params(exe);
  Inputs in(400);
  const Outputs out = run_both(exe, params, in, 400);
  for (std::size_t i = 0; i < 400; ++i) {
    const auto [acc, count] = loop_reference(in.P[0][i], in.P[1][i]);
    EXPECT_EQ(out.color[0][i], acc) << i;
    EXPECT_EQ(out.color[1][i], count) << i;
  }
}

TEST(VmExec, RunawayLoopIsAnErrorNamingTheLine) {
  Builder b;
  b.p.source_name = "spin.ptl";
  const Reg x = b.input("P", 0);
  const auto loop = b.p.add_loop();
  const auto top = b.p.add_label();
  b.p.emit(Op::LoopBegin, {}, {}, loop);
  b.p.emit(Op::Label, {}, {}, top);
  b.p.emit(Op::LoopTick, {}, {}, loop, SourceLoc{7, 5});
  b.assign(Op::FAdd, x, {x, x});
  b.p.emit(Op::Jump, {}, {}, top);
  b.color({x, x, x});
  const Executable exe(b.p);
  const ParameterValues params(exe);
  Inputs in(8);
  const std::string expected =
      "spin.ptl:7: error: loop ran more than 1000 iterations (raise --max-iterations if this is "
      "intended)";
  for (int which = 0; which < 2; ++which) {
    try {
      if (which == 0) {
        run_with<BatchExecutor>(exe, params, in, 8, false, {}, 1, budget(1000));
      } else {
        run_with<ScalarExecutor>(exe, params, in, 8, false, {}, 1, budget(1000));
      }
      ADD_FAILURE() << "no error";
    } catch (const UserError& e) {
      EXPECT_EQ(e.what(), expected);
    }
  }
}

TEST(VmExec, LoopJustUnderTheBudgetRuns) {
  // Lane trip counts up to 11: a budget of 12 ticks (11 iterations + the exit test) is enough.
  const Executable exe(loop_program());
  const ParameterValues params(exe);
  Inputs in(200, 1, 3.6f, 3.9f);  // int(|x| * 3) = 10 or 11
  for (float& y : in.P[1]) y = -y;  // acc stays negative: no lane breaks out early
  EXPECT_NO_THROW((run_with<BatchExecutor>(exe, params, in, 200, false, {}, 1, budget(12))));
  EXPECT_THROW((run_with<BatchExecutor>(exe, params, in, 200, false, {}, 1, budget(9))),
               UserError);
}

TEST(VmExec, ScalarExecutorTracesEveryInstruction) {
  const Executable exe(if_else_program());
  const ParameterValues params(exe);
  Inputs in(1);
  in.P[0][0] = -3.0f;
  std::vector<std::size_t> pcs;
  std::vector<std::uint32_t> first_values;
  ExecOptions options;
  options.trace = [&](std::size_t pc, std::span<const std::uint32_t> dst) {
    pcs.push_back(pc);
    if (!dst.empty()) first_values.push_back(dst[0]);
  };
  run_with<ScalarExecutor>(exe, params, in, 1, false, {}, 1, options);
  // x < 0: the then-block runs, the else-block is skipped from its br_none to its label.
  const auto& code = exe.program().code;
  ASSERT_FALSE(pcs.empty());
  EXPECT_EQ(pcs.front(), 0u);
  EXPECT_EQ(pcs.back(), code.size() - 1);
  EXPECT_LT(pcs.size(), code.size());
  EXPECT_EQ(first_values[0], bits(0.0f));  // const 0
  EXPECT_EQ(first_values[1], 1u);          // P.x < 0
}

TEST(VmExec, DiscardClearsColourAndOpacity) {
  Builder b;
  const Reg x = b.input("P", 0);
  const Reg discard = b.op(Op::FGt, {x, b.constant(1.0f)});
  b.p.discard = discard;
  b.color({b.constant(1.0f), b.constant(0.5f), b.constant(0.25f), b.constant(0.75f)});
  b.output("Oout", ir::OutputRole::Opacity, {b.constant(0.8f)});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  Inputs in(100);
  const Outputs out = run_both(exe, params, in, 100);
  for (std::size_t i = 0; i < 100; ++i) {
    const bool gone = in.P[0][i] > 1.0f;
    EXPECT_EQ(out.color[0][i], gone ? 0.0f : 1.0f);
    EXPECT_EQ(out.color[2][i], gone ? 0.0f : 0.25f);
    EXPECT_EQ(out.color[3][i], gone ? 0.0f : 0.75f);
    EXPECT_EQ(out.opacity[i], gone ? 0.0f : 0.8f);
  }
}

// Shading points laid out as 2x2 quads over a 32-pixel-wide image: uv = (x / 4, y / 8).
Inputs quad_inputs(std::size_t count) {
  Inputs in(count);
  for (std::size_t lane = 0; lane < count; ++lane) {
    const std::size_t q = lane / 4, corner = lane % 4;
    const std::size_t x = (q % 16) * 2 + corner % 2, y = (q / 16) * 2 + corner / 2;
    in.uv[0][lane] = static_cast<float>(x) * 0.25f;
    in.uv[1][lane] = static_cast<float>(y) * 0.125f;
  }
  return in;
}

TEST(VmExec, DerivativesOnQuads) {
  Builder b;
  const Reg u = b.input("uv", 0), v = b.input("uv", 1);
  const Reg dx = b.op(Op::DFdx, {b.op(Op::FMul, {u, b.constant(2.0f)})});
  const Reg dy = b.op(Op::DFdy, {b.op(Op::FMul, {v, b.constant(3.0f)})});
  // A product, so that the two lanes of a row differ in dFdy and the two of a column in dFdx.
  const Reg uvv = b.op(Op::FMul, {u, v});
  const Reg dxy = b.op(Op::DFdx, {uvv}), dyx = b.op(Op::DFdy, {uvv});
  const Reg du = b.op(Op::DFdx, {b.param("k", 5.0f)});  // uniform: 0
  b.color({dx, dy, du, b.constant(1.0f)});
  b.output("cross", ir::OutputRole::Other, {dxy, dyx});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  const Inputs in = quad_inputs(512);
  const Outputs out = run_both(exe, params, in, 512, true, {"cross"}, 2);
  for (std::size_t lane = 0; lane < 512; ++lane) {
    EXPECT_EQ(out.color[0][lane], 0.5f);
    EXPECT_EQ(out.color[1][lane], 0.375f);
    EXPECT_EQ(out.color[2][lane], 0.0f);
    const std::size_t q = lane & ~std::size_t{3}, corner = lane % 4;
    auto at = [&](std::size_t c) { return in.uv[0][q + c] * in.uv[1][q + c]; };
    const float row = corner < 2 ? at(1) - at(0) : at(3) - at(2);
    const float column = corner % 2 == 0 ? at(2) - at(0) : at(3) - at(1);
    EXPECT_EQ(out.other[0][lane], row) << lane;
    EXPECT_EQ(out.other[1][lane], column) << lane;
  }
  // Without quads, derivatives are 0.
  const Outputs flat = run_both(exe, params, in, 512, false, {"cross"}, 2);
  for (std::size_t lane = 0; lane < 512; ++lane) {
    EXPECT_EQ(flat.color[0][lane], 0.0f);
    EXPECT_EQ(flat.other[1][lane], 0.0f);
  }
}

TEST(VmExec, ParametersMustBelongToTheExecutable) {
  const Executable a(if_else_program()), b(if_else_program());
  const ParameterValues pb(b);
  EXPECT_THROW(BatchExecutor(a, pb), std::invalid_argument);
  EXPECT_THROW(ScalarExecutor(a, pb), std::invalid_argument);
  const Executable copy = b;  // copies share the decoded program
  EXPECT_NO_THROW(BatchExecutor(copy, pb));
}

TEST(VmExec, QuadsNeedACountDivisibleByFour) {
  const Executable exe(if_else_program());
  const ParameterValues params(exe);
  Inputs in(8);
  Outputs out(8);
  BatchExecutor run(exe, params);
  EXPECT_THROW(run.run(in.batch(6, true), out.batch()), std::invalid_argument);
}

TEST(VmExec, InputDefaultsAndTime) {
  Builder b;
  const Reg nz = b.input("N", 2), iz = b.input("I", 2), u = b.input("uv", 1),
            pref = b.input("Pref", 0), t = b.input("time", 0);
  b.color({nz, iz, u, b.op(Op::FAdd, {pref, t})});
  const Executable exe(b.uniform_marked());
  EXPECT_TRUE(exe.uniform(t));
  EXPECT_FALSE(exe.uniform(nz));
  const ParameterValues params(exe);
  Inputs in(10);
  ShadingBatch batch;  // every array null: the defaults
  batch.count = 10;
  batch.time = 2.5f;
  for (int which = 0; which < 2; ++which) {
    Outputs out(10);
    if (which == 0) {
      BatchExecutor(exe, params).run(batch, out.batch());
    } else {
      ScalarExecutor(exe, params).run(batch, out.batch());
    }
    for (std::size_t i = 0; i < 10; ++i) {
      EXPECT_EQ(out.color[0][i], 1.0f);
      EXPECT_EQ(out.color[1][i], -1.0f);
      EXPECT_EQ(out.color[2][i], 0.0f);
      EXPECT_EQ(out.color[3][i], 2.5f);
      EXPECT_EQ(out.normal[2][i], 1.0f);  // no Normal output: the input N
    }
  }
  // Pref defaults to P.
  const Outputs out = run_both(exe, params, in, 10);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(out.color[3][i], in.P[0][i] + 0.5f);
    EXPECT_EQ(out.normal[0][i], in.N[0][i]);
  }
}

TEST(VmExec, SurfaceColourDefaultsToWhiteAndReadsItsPlanes) {
  Builder b;
  b.color({b.input("Cd", 0), b.input("Cd", 1), b.input("Cd", 2), b.input("Cd", 3)});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  std::vector<float> planes[4];
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < 8; ++i) planes[c].push_back(0.1f * static_cast<float>(c) + 0.01f * static_cast<float>(i));
  for (int given = 0; given < 2; ++given) {
    ShadingBatch batch;
    batch.count = 8;
    if (given)
      for (int c = 0; c < 4; ++c) batch.Cd[c] = planes[c].data();
    for (int which = 0; which < 2; ++which) {
      Outputs out(8);
      if (which == 0) {
        BatchExecutor(exe, params).run(batch, out.batch());
      } else {
        ScalarExecutor(exe, params).run(batch, out.batch());
      }
      for (int c = 0; c < 4; ++c)
        for (std::size_t i = 0; i < 8; ++i)
          EXPECT_EQ(out.color[c][i], given ? planes[c][i] : 1.0f) << c << " " << i;
    }
  }
}

TEST(VmExec, OutputsByRoleAndName) {
  Builder b;
  const Reg x = b.input("P", 0);
  const Reg count = b.op(Op::FToI, {b.op(Op::FMul, {x, b.constant(10.0f)})});
  b.output("Nout", ir::OutputRole::Normal, {x, x, b.constant(2.0f)});
  b.output("Oout", ir::OutputRole::Opacity, {b.constant(0.5f)});
  b.output("ticks", ir::OutputRole::Other, {count});
  b.output("big", ir::OutputRole::Other, {b.op(Op::FGt, {x, b.constant(0.0f)})});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  Inputs in(50);
  const Outputs out = run_both(exe, params, in, 50, false, {"ticks", "big"});
  for (std::size_t i = 0; i < 50; ++i) {
    const float xi = in.P[0][i];
    EXPECT_EQ(out.color[0][i], 0.0f);  // no colour output: (0, 0, 0, 1)
    EXPECT_EQ(out.color[3][i], 1.0f);
    EXPECT_EQ(out.normal[0][i], xi);
    EXPECT_EQ(out.normal[2][i], 2.0f);
    EXPECT_EQ(out.opacity[i], 0.5f);
    EXPECT_EQ(out.other[0][i], static_cast<float>(static_cast<int>(xi * 10.0f)));
    EXPECT_EQ(out.other[1][i], xi > 0.0f ? 1.0f : 0.0f);
  }
  EXPECT_THROW((run_with<BatchExecutor>(exe, params, in, 50, false, {"roughness"})), UserError);
  EXPECT_THROW((run_with<ScalarExecutor>(exe, params, in, 50, false, {"roughness"})), UserError);
  // Null planes are skipped.
  Outputs partial(50);
  OutputBatch only_red;
  only_red.color[0] = partial.color[0].data();
  BatchExecutor(exe, params).run(in.batch(50), only_red);
  EXPECT_EQ(partial.color[0][3], 0.0f);
  EXPECT_EQ(partial.color[1][3], -999.0f);
}

TEST(VmExec, Parameters) {
  Builder b;
  const Reg x = b.input("P", 0);
  const Reg scale = b.param("scale", 2.0f);
  const Reg steps = b.param_int("steps", 3);
  const Reg on = b.reg(Type::Bool, "on");
  b.p.params.push_back({"on", "bool", {on}, {1u}, {}});
  const Reg y = b.op(Op::FMul, {b.op(Op::FMul, {x, scale}), b.op(Op::IToF, {steps})});
  b.color({y, b.op(Op::BToF, {on}), scale});
  const Executable exe(b.uniform_marked());
  EXPECT_TRUE(exe.uniform(scale));
  ParameterValues params(exe);
  Inputs in(20);
  Outputs out = run_both(exe, params, in, 20);
  EXPECT_EQ(out.color[0][4], in.P[0][4] * 2.0f * 3.0f);
  EXPECT_EQ(out.color[1][4], 1.0f);
  params.set("scale", {0.5});
  params.set("steps", {-4});
  params.set("on", {0});
  out = run_both(exe, params, in, 20);
  EXPECT_EQ(out.color[0][4], in.P[0][4] * 0.5f * -4.0f);
  EXPECT_EQ(out.color[1][4], 0.0f);
  EXPECT_EQ(out.color[2][4], 0.5f);
  EXPECT_THROW(params.set("scael", {1.0}), UserError);
  EXPECT_THROW(params.set("scale", {1.0, 2.0}), UserError);
  EXPECT_THROW(params.set("steps", {2.5}), UserError);
  EXPECT_THROW(params.set("on", {2}), UserError);
  params.reset();
  EXPECT_EQ(params.bits("scale")[0], bits(2.0f));
}

// The same bits for every batch size and every split of the points into calls.
TEST(VmExec, ResultsDoNotDependOnBatchSizeOrSplitting) {
  for (const ir::Program& program : {if_else_program(), loop_program()}) {
    const Executable exe(program);
    const ParameterValues params(exe);
    constexpr std::size_t kAll = 1000;
    Inputs in(kAll, 11);
    const Outputs all = run_both(exe, params, in, kAll);
    for (std::size_t size : {1, 3, 4, 255, 256, 257, 1000}) {
      const Outputs part = run_both(exe, params, in, size);
      for (std::size_t i = 0; i < size; ++i)
        ASSERT_EQ(bits(part.color[0][i]), bits(all.color[0][i])) << size << " " << i;
    }
    // One executor, the points in uneven calls.
    Outputs pieces(kAll);
    BatchExecutor run(exe, params);
    std::size_t offset = 0;
    for (std::size_t size : {3, 254, 1, 500, 242}) {
      run.run(in.batch(size, false, offset), pieces.batch(offset));
      offset += size;
    }
    expect_same_bits(pieces, all, "split");
  }
}

TEST(VmExec, UniformMarksChangeNothing) {
  for (const ir::Program& marked : {if_else_program(), loop_program()}) {
    ir::Program unmarked = marked;
    for (auto& info : unmarked.regs) info.uniform = false;
    const Executable a(marked), b(unmarked);
    const ParameterValues pa(a), pb(b);
    Inputs in(300);
    expect_same_bits(run_both(a, pa, in, 300), run_both(b, pb, in, 300), "marks");
  }
}

// A uniform mark on a register written from varying values is ignored, not trusted.
TEST(VmExec, WrongUniformMarksAreDemoted) {
  Builder b;
  const Reg x = b.input("P", 0);
  const Reg y = b.op(Op::FMul, {x, b.constant(3.0f)});
  b.color({y, y, y});
  ir::Program p = b.p;
  for (auto& info : p.regs) info.uniform = true;  // P too
  const Executable exe(p);
  EXPECT_FALSE(exe.uniform(x));
  EXPECT_FALSE(exe.uniform(y));
  const ParameterValues params(exe);
  Inputs in(40);
  const Outputs out = run_both(exe, params, in, 40);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(out.color[1][i], in.P[0][i] * 3.0f);
}

// A register read before any write reads 0 in every batch, whatever earlier batches left.
TEST(VmExec, UnwrittenRegistersReadZero) {
  Builder b;
  const Reg x = b.input("P", 0);
  const Reg y = b.reg();
  const Reg m = b.op(Op::FGt, {x, b.constant(0.0f)});
  b.assign(Op::Sel, y, {m, x, y});
  const Reg uniform_unset = b.reg();
  b.color({y, uniform_unset, y});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  Inputs in(300);
  BatchExecutor run(exe, params);
  Outputs first(300), second(300);
  run.run(in.batch(300), first.batch());
  run.run(in.batch(300), second.batch());
  expect_same_bits(first, second, "second run");
  const Outputs scalar = run_with<ScalarExecutor>(exe, params, in, 300);
  expect_same_bits(first, scalar, "scalar");
  for (std::size_t i = 0; i < 300; ++i) {
    EXPECT_EQ(first.color[0][i], in.P[0][i] > 0.0f ? in.P[0][i] : 0.0f);
    EXPECT_EQ(first.color[1][i], 0.0f);
  }
}

TEST(VmExec, ThreadsShareAnExecutable) {
  const Executable exe(loop_program());
  const ParameterValues params(exe);
  Inputs in(2000, 9);
  const Outputs reference = run_with<BatchExecutor>(exe, params, in, 2000);
  std::vector<Outputs> results(4, Outputs(2000));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      BatchExecutor run(exe, params);
      for (std::size_t offset = 0; offset < 2000; offset += 100)
        run.run(in.batch(100, false, offset), results[t].batch(offset));
    });
  }
  for (auto& thread : threads) thread.join();
  for (const Outputs& r : results) expect_same_bits(r, reference, "thread");
}

// A long chain of temporaries needs a handful of planes, not one per register.
TEST(VmExec, RegistersThatAreNeverLiveTogetherSharePlanes) {
  Builder b;
  Reg x = b.input("P", 0);
  const Reg y = b.input("P", 1);
  for (int i = 0; i < 200; ++i) x = b.op(i % 2 ? Op::FMul : Op::FAdd, {x, y});
  b.color({x, y, x});
  const Executable exe(b.uniform_marked());
  EXPECT_LE(exe.decoded().plane_count, 4u);
  const ParameterValues params(exe);
  Inputs in(300);
  const Outputs out = run_both(exe, params, in, 300);
  float expected = in.P[0][7];
  for (int i = 0; i < 200; ++i) expected = i % 2 ? expected * in.P[1][7] : expected + in.P[1][7];
  EXPECT_EQ(out.color[0][7], expected);
}

TEST(VmExec, MalformedProgramsAreRejected) {
  {
    Builder b;
    b.p.emit(Op::FAdd, {0}, {5, 6});
    EXPECT_THROW(Executable{b.p}, std::invalid_argument);
  }
  {
    Builder b;
    const Reg m = b.constant_bool(true);
    b.p.emit(Op::BranchNone, {}, {m}, b.p.add_label());  // label never placed
    EXPECT_THROW(Executable{b.p}, std::invalid_argument);
  }
  {
    Builder b;
    const Reg x = b.input("P", 0);
    b.p.emit(Op::FAdd, {x}, {x});  // one source short
    EXPECT_THROW(Executable{b.p}, std::invalid_argument);
  }
}

}  // namespace
}  // namespace proctex::vm::test
