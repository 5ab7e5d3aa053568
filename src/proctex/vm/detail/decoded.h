#pragma once
// An ir::Program decoded for execution (built once by Executable, then read-only): instructions
// with resolved jump targets and chosen kernels, and the register layout that says which
// registers are uniform and which need a plane of kBatchLanes values.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "proctex/base/source_loc.h"
#include "proctex/ir/program.h"
#include "proctex/vm/detail/batch_kernels.h"
#include "proctex/vm/detail/scalar_ops.h"

namespace proctex::vm::detail {

enum class Exec : std::uint8_t {
  Lane,   // a lane function of the sources (scalar_ops.h)
  Const,  // dst = imm
  DFdx,
  DFdy,
  Noise,
  Spline,
  Texture,
  Label,
  Jump,
  BranchNone,
  BranchAny,
  LoopBegin,
  LoopTick,
};

struct DecodedInstruction {
  Exec exec = Exec::Label;
  ir::Op op = ir::Op::Label;
  // Every source and destination is uniform: run once per batch on the uniform slots.
  bool uniform = false;
  // Operands: Decoded::operands[dst .. dst + dst_count) and [src .. src + src_count).
  std::uint32_t dst = 0, dst_count = 0, src = 0, src_count = 0;
  // Const: the bits. LoopBegin, LoopTick: the loop id. Spline: components per knot.
  // Noise: the executor's cache slot for this instruction.
  std::uint32_t imm = 0;
  std::uint32_t target = 0;  // Jump, BranchNone, BranchAny: the pc of the label
  std::uint32_t site = 0;    // Noise: index into Program::noise_sites; Texture: the slot
  LaneFunction lane = nullptr;
  BatchKernel kernel = nullptr;
  SourceLoc loc;
};

// Where a shading input comes from.
enum class InputSource : std::uint8_t { P, N, Uv, Pref, I, Time, Tile, C, Cd, FragCoord };

struct InputSlot {
  ir::Reg reg;
  InputSource source;
  int component;
};

// A surface field: Decoded::fields[k] is field slot k, which each run points at the batch's
// values of that name (or at nothing: 0 on every lane).
struct FieldSlot {
  ir::Reg reg;
  std::string name;
};

inline constexpr std::uint32_t kNoPlane = std::numeric_limits<std::uint32_t>::max();

struct Decoded {
  ir::Program program;
  std::vector<DecodedInstruction> code;
  std::vector<ir::Reg> operands;

  // Per register: uniform after checking the pass's marks against the code (a register written
  // from a varying source, or an input that varies, is varying), and its plane (kNoPlane for a
  // uniform register that no varying instruction reads as a plane).
  std::vector<std::uint8_t> uniform;
  std::vector<std::uint32_t> plane;
  std::uint32_t plane_count = 0;
  // Registers some path may read before writing them: zeroed at the start of every batch, so
  // that results never depend on earlier batches.
  std::vector<ir::Reg> zero_at_start;

  std::vector<InputSlot> inputs;
  std::vector<FieldSlot> fields;
  std::vector<ir::Reg> color, normal;
  std::optional<ir::Reg> opacity;
  std::uint32_t noise_instructions = 0;
  std::uint32_t loop_count = 0;

  const ir::Reg* dst(const DecodedInstruction& in) const { return operands.data() + in.dst; }
  const ir::Reg* src(const DecodedInstruction& in) const { return operands.data() + in.src; }
};

}  // namespace proctex::vm::detail
