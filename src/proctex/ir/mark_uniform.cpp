#include <string>
#include <vector>

#include "proctex/ir/passes.h"
#include "proctex/ir/printer.h"

namespace proctex::ir {

void mark_uniform(Program& program) {
  for (RegisterInfo& info : program.regs) info.uniform = true;
  for (const InputBinding& input : program.inputs) {
    const InputInfo* info = find_input(input.name);
    if (!info || info->varying) program.regs[input.reg].uniform = false;
  }
  for (const FieldBinding& field : program.fields) program.regs[field.reg].uniform = false;
  // Registers only become varying, so this reaches a fixed point; registers written in a loop
  // may need several sweeps (a value read before the instruction that makes it varying).
  for (bool changed = true; changed;) {
    changed = false;
    for (const Instruction& in : program.code) {
      if (in.dst.empty()) continue;
      bool uniform = true;
      if (in.op == Op::Noise) {
        // Only the coordinates decide; the configuration operands must be uniform anyway.
        const std::size_t dims = program.noise_sites[in.imm].dims;
        for (std::size_t i = 0; i < dims; ++i) uniform = uniform && program.regs[in.src[i]].uniform;
      } else {
        for (Reg reg : in.src) uniform = uniform && program.regs[reg].uniform;
      }
      if (uniform) continue;
      for (Reg reg : in.dst) {
        if (program.regs[reg].uniform) changed = true;
        program.regs[reg].uniform = false;
      }
    }
  }
}

std::vector<Diagnostic> check_uniform_operands(const Program& program) {
  static constexpr const char* kConfigNames[] = {
      "seed", "octaves", "lacunarity", "gain", "offset", "ridge gain", "gradient weight",
      "jitter", "warp amplitude", "warp frequency"};
  std::vector<Diagnostic> diagnostics;
  for (const Instruction& in : program.code) {
    if (in.op != Op::Noise) continue;
    const NoiseSite& site = program.noise_sites[in.imm];
    for (std::size_t i = site.dims; i < in.src.size(); ++i) {
      if (program.regs[in.src[i]].uniform) continue;
      const std::size_t config = i - site.dims;
      const std::string what = config < static_cast<std::size_t>(kNoiseConfigCount)
                                   ? kConfigNames[config]
                                   : "period";
      diagnostics.push_back(
          {Severity::Error, in.loc,
           "the " + what + " of this " + std::string(noise_basis_name(site.basis)) +
               " noise varies from point to point; it must be uniform (constants, uniforms and "
               "expressions of them)"});
      break;
    }
  }
  return diagnostics;
}

}  // namespace proctex::ir
