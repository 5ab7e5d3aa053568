// libFuzzer target for the PTL front end: any byte string must compile to diagnostics or to a
// program that verifies, optimises and runs (a few points, a small loop budget) without a
// crash, a hang or a sanitizer report. Built by the `fuzz` preset; run with scripts/fuzz.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "proctex/base/error.h"
#include "proctex/ir/passes.h"
#include "proctex/ir/verify.h"
#include "proctex/lang/compiler.h"
#include "proctex/vm/batch_executor.h"
#include "proctex/vm/evaluate_constant.h"
#include "proctex/vm/executable.h"
#include "proctex/vm/parameter_values.h"
#include "proctex/vm/scalar_executor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view source(reinterpret_cast<const char*>(data), size);
  proctex::lang::CompileOutput output = proctex::lang::compile(source, "fuzz.ptl", proctex::vm::evaluate_constant);
  if (!output.program) return 0;
  // The front end must only ever produce valid IR.
  if (!proctex::ir::verify(*output.program).empty()) __builtin_trap();
  const auto problems = proctex::ir::optimize(*output.program, proctex::vm::evaluate_constant);
  if (!problems.empty()) return 0;
  if (!proctex::ir::verify(*output.program).empty()) __builtin_trap();
  const proctex::vm::Executable executable(std::move(*output.program));
  const proctex::vm::ParameterValues parameters(executable);
  proctex::vm::ExecOptions options;
  options.max_iterations = 64;
  float x[8] = {0.0f, 0.5f, 1.0f, -2.5f, 0.25f, 3.0f, -0.75f, 100.0f};
  float y[8] = {0.0f, 0.25f, -1.0f, 7.0f, 0.5f, 0.125f, 2.0f, -100.0f};
  float r[8], g[8], b[8], a[8];
  proctex::vm::ShadingBatch batch;
  batch.count = 8;
  batch.quads = true;
  batch.P[0] = x;
  batch.P[1] = y;
  batch.uv[0] = x;
  batch.uv[1] = y;
  proctex::vm::OutputBatch out;
  out.color[0] = r;
  out.color[1] = g;
  out.color[2] = b;
  out.color[3] = a;
  try {
    proctex::vm::BatchExecutor(executable, parameters, options).run(batch, out);
    proctex::vm::ScalarExecutor(executable, parameters, options).run(batch, out);
  } catch (const proctex::UserError&) {
    // A loop over its budget or an impossible noise spec: a proper error.
  }
  return 0;
}
