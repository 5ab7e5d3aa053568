#pragma once
// Shared by the fuzz targets that produce IR (the PTL front end, the IR assembler): a program
// that verifies must optimise, still verify, and run a few points on both executors without a
// crash, a hang or a sanitizer report; a UserError (a loop over its budget, an impossible noise
// spec) is a proper end. A program that breaks an invariant traps, which libFuzzer reports.
#include "proctex/base/error.h"
#include "proctex/ir/passes.h"
#include "proctex/ir/verify.h"
#include "proctex/vm/batch_executor.h"
#include "proctex/vm/evaluate_constant.h"
#include "proctex/vm/executable.h"
#include "proctex/vm/parameter_values.h"
#include "proctex/vm/scalar_executor.h"

namespace proctex::fuzz {

inline void optimise_and_run(ir::Program program) {
  if (!ir::verify(program).empty()) __builtin_trap();
  const auto problems = ir::optimize(program, vm::evaluate_constant);
  if (!problems.empty()) return;
  if (!ir::verify(program).empty()) __builtin_trap();
  const vm::Executable executable(std::move(program));
  const vm::ParameterValues parameters(executable);
  vm::ExecOptions options;
  options.max_iterations = 64;
  float x[8] = {0.0f, 0.5f, 1.0f, -2.5f, 0.25f, 3.0f, -0.75f, 100.0f};
  float y[8] = {0.0f, 0.25f, -1.0f, 7.0f, 0.5f, 0.125f, 2.0f, -100.0f};
  float r[8], g[8], b[8], a[8];
  vm::ShadingBatch batch;
  batch.count = 8;
  batch.quads = true;
  batch.P[0] = x;
  batch.P[1] = y;
  batch.uv[0] = x;
  batch.uv[1] = y;
  vm::OutputBatch out;
  out.color[0] = r;
  out.color[1] = g;
  out.color[2] = b;
  out.color[3] = a;
  try {
    vm::BatchExecutor(executable, parameters, options).run(batch, out);
    vm::ScalarExecutor(executable, parameters, options).run(batch, out);
  } catch (const UserError&) {
  }
}

}  // namespace proctex::fuzz
