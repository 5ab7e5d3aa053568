// libFuzzer target for the IR assembler (`proctex run-ir`): any text must give diagnostics or a
// program; a program that verifies must optimise and run like the front end's. Run with
// scripts/fuzz ir.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "proctex/ir/assembler.h"
#include "run_program.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  proctex::ir::AssembleOutput output = proctex::ir::assemble(text);
  if (!output.program) return 0;
  // The assembler may give programs that break invariants only the verifier checks, as
  // `proctex run-ir` does verify them; those are errors, not runs.
  if (!proctex::ir::verify(*output.program).empty()) return 0;
  proctex::fuzz::optimise_and_run(std::move(*output.program));
  return 0;
}
