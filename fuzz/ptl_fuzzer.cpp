// libFuzzer target for the PTL front end: any byte string must compile to diagnostics or to a
// program that verifies, optimises and runs (a few points, a small loop budget) without a
// crash, a hang or a sanitizer report. Built by the `fuzz` preset; run with scripts/fuzz ptl.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "proctex/lang/compiler.h"
#include "run_program.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view source(reinterpret_cast<const char*>(data), size);
  proctex::lang::CompileOutput output = proctex::lang::compile(source, "fuzz.ptl", proctex::vm::evaluate_constant);
  // The front end must only ever produce valid IR (optimise_and_run traps otherwise).
  if (output.program) proctex::fuzz::optimise_and_run(std::move(*output.program));
  return 0;
}
