#include "proctex/vm/executable.h"

#include <stdexcept>
#include <string>

#include "proctex/vm/detail/decoded.h"
#include "proctex/vm/detail/register_analysis.h"

namespace proctex::vm {
namespace {

using detail::Decoded;
using detail::DecodedInstruction;
using detail::Exec;

[[noreturn]] void malformed(const std::string& what) {
  throw std::invalid_argument("malformed IR program: " + what);
}

std::string where(std::size_t pc, const ir::Instruction& in) {
  return "instruction " + std::to_string(pc) + " (" + std::string(ir::op_info(in.op).name) + ")";
}

Exec exec_of(ir::Op op) {
  switch (op) {
    case ir::Op::Const: return Exec::Const;
    case ir::Op::DFdx: return Exec::DFdx;
    case ir::Op::DFdy: return Exec::DFdy;
    case ir::Op::Noise: return Exec::Noise;
    case ir::Op::Spline: return Exec::Spline;
    case ir::Op::Texture: return Exec::Texture;
    case ir::Op::Label: return Exec::Label;
    case ir::Op::Jump: return Exec::Jump;
    case ir::Op::BranchNone: return Exec::BranchNone;
    case ir::Op::BranchAny: return Exec::BranchAny;
    case ir::Op::LoopBegin: return Exec::LoopBegin;
    case ir::Op::LoopTick: return Exec::LoopTick;
    default: return Exec::Lane;
  }
}

// Operand counts and indices, so that execution never reads out of bounds.
void check_instruction(const ir::Program& p, std::size_t pc, const ir::Instruction& in) {
  for (ir::Reg r : in.dst)
    if (r >= p.regs.size()) malformed(where(pc, in) + ": register " + std::to_string(r));
  for (ir::Reg r : in.src)
    if (r >= p.regs.size()) malformed(where(pc, in) + ": register " + std::to_string(r));
  std::size_t dsts = 0, srcs = 0;
  switch (in.op) {
    case ir::Op::Noise: {
      if (in.imm >= p.noise_sites.size()) malformed(where(pc, in) + ": no such noise site");
      const ir::NoiseSite& site = p.noise_sites[in.imm];
      if (site.dims < 1 || site.dims > 4) malformed(where(pc, in) + ": noise dims");
      dsts = site.destination_count();
      srcs = site.source_count();
      break;
    }
    case ir::Op::Spline: {
      const std::size_t k = in.imm;
      if (k != 1 && k != 3 && k != 4) malformed(where(pc, in) + ": spline components");
      if (in.src.empty() || (in.src.size() - 1) % k != 0 || (in.src.size() - 1) / k < 4)
        malformed(where(pc, in) + ": spline needs t and at least 4 knots");
      dsts = k;
      srcs = in.src.size();
      break;
    }
    case ir::Op::Texture: {
      const ir::TextureMode mode = ir::texture_mode(in.imm);
      if (ir::texture_slot(in.imm) >= p.textures.size() || static_cast<int>(mode) >= ir::kTextureModeCount)
        malformed(where(pc, in) + ": no such texture slot or mode");
      dsts = ir::texture_destination_count(mode);
      srcs = ir::texture_source_count(mode);
      break;
    }
    case ir::Op::Label:
    case ir::Op::Jump:
    case ir::Op::BranchNone:
    case ir::Op::BranchAny:
      if (in.imm >= p.label_count) malformed(where(pc, in) + ": no such label");
      srcs = ir::op_info(in.op).src_types.size();
      break;
    case ir::Op::LoopBegin:
    case ir::Op::LoopTick:
      if (in.imm >= p.loop_count) malformed(where(pc, in) + ": no such loop");
      break;
    default:
      dsts = ir::op_info(in.op).dst_types.size();
      srcs = ir::op_info(in.op).src_types.size();
  }
  if (in.dst.size() != dsts || in.src.size() != srcs) {
    malformed(where(pc, in) + ": " + std::to_string(in.dst.size()) + " destinations and " +
              std::to_string(in.src.size()) + " sources, expected " + std::to_string(dsts) +
              " and " + std::to_string(srcs));
  }
}

std::vector<std::uint32_t> resolve_labels(const ir::Program& p) {
  constexpr std::uint32_t kUnset = ~0u;
  std::vector<std::uint32_t> label_pc(p.label_count, kUnset);
  for (std::size_t pc = 0; pc < p.code.size(); ++pc) {
    const ir::Instruction& in = p.code[pc];
    if (in.op != ir::Op::Label) continue;
    if (label_pc[in.imm] != kUnset) malformed(where(pc, in) + ": label defined twice");
    label_pc[in.imm] = static_cast<std::uint32_t>(pc);
  }
  for (std::size_t pc = 0; pc < p.code.size(); ++pc) {
    const ir::Instruction& in = p.code[pc];
    const bool jumps =
        in.op == ir::Op::Jump || in.op == ir::Op::BranchNone || in.op == ir::Op::BranchAny;
    if (jumps && label_pc[in.imm] == kUnset) malformed(where(pc, in) + ": label never defined");
  }
  return label_pc;
}

void check_tables(const ir::Program& p) {
  auto check = [&](ir::Reg r, const std::string& what) {
    if (r >= p.regs.size()) malformed(what + ": register " + std::to_string(r));
  };
  for (const ir::InputBinding& input : p.inputs) {
    const ir::InputInfo* info = ir::find_input(input.name);
    if (!info) malformed("unknown input '" + input.name + "'");
    if (input.component < 0 || input.component >= info->components)
      malformed("input " + input.name + " has no component " + std::to_string(input.component));
    check(input.reg, "input " + input.name);
  }
  for (std::size_t i = 0; i < p.fields.size(); ++i) {
    const ir::FieldBinding& field = p.fields[i];
    if (!ir::valid_field_name(field.name)) malformed("bad field name '" + field.name + "'");
    for (std::size_t j = 0; j < i; ++j)
      if (p.fields[j].name == field.name) malformed("field " + field.name + " bound twice");
    check(field.reg, "field " + field.name);
  }
  for (const ir::Parameter& param : p.params) {
    if (param.defaults.size() != param.regs.size())
      malformed("parameter " + param.name + ": defaults and registers differ in number");
    for (ir::Reg r : param.regs) check(r, "parameter " + param.name);
  }
  for (const ir::Output& output : p.outputs)
    for (ir::Reg r : output.regs) check(r, "output " + output.name);
  if (p.discard) check(*p.discard, "discard");
}

detail::InputSource input_source(std::string_view name) {
  if (name == "P") return detail::InputSource::P;
  if (name == "N") return detail::InputSource::N;
  if (name == "uv") return detail::InputSource::Uv;
  if (name == "Pref") return detail::InputSource::Pref;
  if (name == "I") return detail::InputSource::I;
  if (name == "tile") return detail::InputSource::Tile;
  if (name == "C") return detail::InputSource::C;
  if (name == "Cd") return detail::InputSource::Cd;
  if (name == "gl_FragCoord") return detail::InputSource::FragCoord;
  return detail::InputSource::Time;
}

// Which uniform registers a varying instruction reads as planes (and so must be broadcast).
void mark_plane_reads(const Decoded& d, const DecodedInstruction& in,
                      std::vector<std::uint8_t>& needs_plane) {
  const ir::Reg* src = d.src(in);
  auto all_uniform = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i)
      if (!d.uniform[src[i]]) return false;
    return true;
  };
  std::size_t from = 0, to = in.src_count;
  switch (in.exec) {
    case Exec::Lane:
      break;
    case Exec::Noise: {
      const ir::NoiseSite& site = d.program.noise_sites[in.site];
      const bool config_uniform = all_uniform(site.dims, in.src_count);
      if (config_uniform && all_uniform(0, site.dims)) return;  // evaluated once
      if (config_uniform) to = site.dims;
      break;
    }
    case Exec::Spline:
      if (all_uniform(1, in.src_count)) to = 1;  // uniform knots are read from the slots
      break;
    case Exec::Texture:
      break;  // a varying lookup reads every source from its plane
    default:
      return;  // derivatives of uniform registers are 0; masks are read from the slots
  }
  for (std::size_t i = from; i < to; ++i) needs_plane[src[i]] = 1;
}

std::shared_ptr<const Decoded> decode(ir::Program program) {
  auto d = std::make_shared<Decoded>();
  d->program = std::move(program);
  const ir::Program& p = d->program;
  for (std::size_t pc = 0; pc < p.code.size(); ++pc) check_instruction(p, pc, p.code[pc]);
  check_tables(p);
  const std::vector<std::uint32_t> label_pc = resolve_labels(p);
  d->uniform = detail::effective_uniform(p);
  d->zero_at_start = detail::maybe_read_unassigned(p, label_pc);
  d->loop_count = p.loop_count;

  for (const ir::Instruction& in : p.code) {
    DecodedInstruction out;
    out.op = in.op;
    out.exec = exec_of(in.op);
    out.loc = in.loc;
    out.imm = in.imm;
    out.dst = static_cast<std::uint32_t>(d->operands.size());
    out.dst_count = static_cast<std::uint32_t>(in.dst.size());
    d->operands.insert(d->operands.end(), in.dst.begin(), in.dst.end());
    out.src = static_cast<std::uint32_t>(d->operands.size());
    out.src_count = static_cast<std::uint32_t>(in.src.size());
    d->operands.insert(d->operands.end(), in.src.begin(), in.src.end());
    out.uniform = !in.dst.empty();
    for (ir::Reg r : in.dst) out.uniform = out.uniform && d->uniform[r];
    for (ir::Reg r : in.src) out.uniform = out.uniform && d->uniform[r];
    switch (out.exec) {
      case Exec::Lane:
        out.lane = detail::lane_op(in.op).function;
        out.kernel = detail::batch_kernel(in.op);
        break;
      case Exec::Jump:
      case Exec::BranchNone:
      case Exec::BranchAny:
        out.target = label_pc[in.imm];
        break;
      case Exec::Noise:
        out.site = in.imm;
        out.imm = d->noise_instructions++;
        break;
      case Exec::Texture:
        out.site = ir::texture_slot(in.imm);
        break;
      default:
        break;
    }
    d->code.push_back(out);
  }

  std::vector<std::uint8_t> needs_plane(p.regs.size());
  for (std::size_t r = 0; r < p.regs.size(); ++r) needs_plane[r] = !d->uniform[r];
  for (const DecodedInstruction& in : d->code)
    if (!in.uniform) mark_plane_reads(*d, in, needs_plane);
  std::vector<ir::Reg> loaded = d->zero_at_start;
  for (const ir::InputBinding& input : p.inputs) loaded.push_back(input.reg);
  for (const ir::FieldBinding& field : p.fields) loaded.push_back(field.reg);
  for (const ir::Parameter& param : p.params) loaded.insert(loaded.end(), param.regs.begin(), param.regs.end());
  d->plane = detail::assign_planes(p, label_pc, needs_plane, loaded, &d->plane_count);

  for (const ir::InputBinding& input : p.inputs)
    d->inputs.push_back({input.reg, input_source(input.name), input.component});
  for (const ir::FieldBinding& field : p.fields) d->fields.push_back({field.reg, field.name});
  for (const ir::Output& output : p.outputs) {
    if (output.role == ir::OutputRole::Color && d->color.empty()) d->color = output.regs;
    if (output.role == ir::OutputRole::Normal && d->normal.empty()) d->normal = output.regs;
    if (output.role == ir::OutputRole::Opacity && !d->opacity && !output.regs.empty())
      d->opacity = output.regs[0];
  }
  return d;
}

}  // namespace

Executable::Executable(ir::Program program) : decoded_(decode(std::move(program))) {}

const ir::Program& Executable::program() const { return decoded_->program; }

const ir::Output* Executable::find_output(std::string_view name) const {
  for (const ir::Output& output : decoded_->program.outputs)
    if (output.name == name) return &output;
  return nullptr;
}

bool Executable::uniform(ir::Reg reg) const { return decoded_->uniform.at(reg) != 0; }

}  // namespace proctex::vm
