#include "proctex/ir/verify.h"

#include <string>

#include "proctex/ir/printer.h"

namespace proctex::ir {

namespace {

class Verifier {
 public:
  explicit Verifier(const Program& program) : program_(program) {}

  std::vector<Diagnostic> run() {
    check_tables();
    std::vector<int> label_definitions(program_.label_count, 0);
    for (const Instruction& in : program_.code) {
      if (in.op == Op::Label && in.imm < program_.label_count) ++label_definitions[in.imm];
    }
    for (std::uint32_t id = 0; id < program_.label_count; ++id)
      if (label_definitions[id] > 1) error({}, "label L" + std::to_string(id) + " is defined more than once");
    for (const Instruction& in : program_.code) check_instruction(in, label_definitions);
    return std::move(diagnostics_);
  }

 private:
  void error(SourceLoc loc, std::string message) {
    diagnostics_.push_back({Severity::Error, loc, std::move(message)});
  }

  bool valid(Reg reg) const { return reg < program_.regs.size(); }

  void check_reg(Reg reg, std::optional<Type> type, std::string_view what, SourceLoc loc,
                 const Instruction* in) {
    const std::string where = in ? " of '" + print_instruction(program_, *in) + "'" : std::string();
    if (!valid(reg)) {
      error(loc, std::string(what) + where + " is register %" + std::to_string(reg) + ", but the program has " +
                     std::to_string(program_.regs.size()) + " registers");
      return;
    }
    if (type && program_.regs[reg].type != *type)
      error(loc, std::string(what) + where + " must be " + type_letter_name(*type) + ", but %" +
                     std::to_string(reg) + " is " + type_letter_name(program_.regs[reg].type));
  }

  static std::string type_letter_name(Type type) {
    switch (type) {
      case Type::Float: return "float";
      case Type::Int: return "int";
      case Type::Bool: return "bool";
    }
    return "?";
  }

  static std::optional<Type> letter_type(char letter) {
    if (letter == 'f') return Type::Float;
    if (letter == 'i') return Type::Int;
    if (letter == 'b') return Type::Bool;
    return std::nullopt;
  }

  void check_tables() {
    for (const InputBinding& input : program_.inputs) {
      const InputInfo* info = find_input(input.name);
      if (!info) error({}, "unknown input '" + input.name + "'");
      else if (input.component < 0 || input.component >= info->components)
        error({}, "input '" + input.name + "' has no component " + std::to_string(input.component));
      check_reg(input.reg, Type::Float, "input " + input.name, {}, nullptr);
    }
    for (std::size_t i = 0; i < program_.fields.size(); ++i) {
      const FieldBinding& field = program_.fields[i];
      if (!valid_field_name(field.name))
        error({}, "bad surface field name '" + field.name + "' (an identifier, not a built-in input)");
      for (std::size_t j = 0; j < i; ++j)
        if (program_.fields[j].name == field.name) error({}, "field '" + field.name + "' is bound twice");
      check_reg(field.reg, Type::Float, "field " + field.name, {}, nullptr);
    }
    for (const Parameter& param : program_.params) {
      if (param.defaults.size() != param.regs.size())
        error(param.loc, "parameter '" + param.name + "' has " + std::to_string(param.regs.size()) +
                             " registers but " + std::to_string(param.defaults.size()) + " defaults");
      for (Reg reg : param.regs) check_reg(reg, std::nullopt, "parameter " + param.name, param.loc, nullptr);
    }
    for (const Output& output : program_.outputs) {
      for (Reg reg : output.regs) check_reg(reg, Type::Float, "output " + output.name, {}, nullptr);
      const std::size_t n = output.regs.size();
      if (output.role == OutputRole::Color && n != 3 && n != 4)
        error({}, "colour output '" + output.name + "' needs 3 or 4 registers");
      if (output.role == OutputRole::Normal && n != 3)
        error({}, "normal output '" + output.name + "' needs 3 registers");
      if (output.role == OutputRole::Opacity && n != 1)
        error({}, "opacity output '" + output.name + "' needs 1 register");
    }
    if (program_.discard) check_reg(*program_.discard, Type::Bool, "the discard register", {}, nullptr);
  }

  void check_counts(const Instruction& in, std::size_t dst, std::size_t src) {
    if (in.dst.size() != dst || in.src.size() != src)
      error(in.loc, "'" + std::string(op_info(in.op).name) + "' takes " + std::to_string(dst) +
                        " destination(s) and " + std::to_string(src) + " source(s), got " +
                        std::to_string(in.dst.size()) + " and " + std::to_string(in.src.size()));
  }

  void check_instruction(const Instruction& in, const std::vector<int>& label_definitions) {
    const OpInfo& info = op_info(in.op);
    if (in.op == Op::Noise) return check_noise(in);
    if (in.op == Op::Spline) return check_spline(in);
    if (in.op == Op::Texture) return check_texture(in);
    check_counts(in, info.dst_types.size(), info.src_types.size());
    if (in.dst.size() != info.dst_types.size() || in.src.size() != info.src_types.size()) return;
    std::optional<Type> any;  // the type shared by the 'x' operands
    auto check = [&](Reg reg, char letter, std::string_view what) {
      if (letter == 'x') {
        if (!valid(reg)) return check_reg(reg, std::nullopt, what, in.loc, &in);
        if (!any) any = program_.regs[reg].type;
        return check_reg(reg, any, what, in.loc, &in);
      }
      check_reg(reg, letter_type(letter), what, in.loc, &in);
    };
    for (std::size_t i = 0; i < in.dst.size(); ++i) check(in.dst[i], info.dst_types[i], "the destination");
    for (std::size_t i = 0; i < in.src.size(); ++i)
      check(in.src[i], info.src_types[i], "operand " + std::to_string(i + 1));
    switch (in.op) {
      case Op::Label:
      case Op::Jump:
      case Op::BranchNone:
      case Op::BranchAny:
        if (in.imm >= program_.label_count || label_definitions[in.imm] == 0)
          error(in.loc, "label L" + std::to_string(in.imm) + " is not defined");
        break;
      case Op::LoopBegin:
      case Op::LoopTick:
        if (in.imm >= program_.loop_count)
          error(in.loc, "loop #" + std::to_string(in.imm) + " is not declared (the program has " +
                            std::to_string(program_.loop_count) + " loops)");
        break;
      default: break;
    }
  }

  void check_texture(const Instruction& in) {
    const TextureMode mode = texture_mode(in.imm);
    if (texture_slot(in.imm) >= program_.textures.size() || static_cast<int>(mode) >= kTextureModeCount) {
      error(in.loc, "texture slot or mode " + std::to_string(in.imm) + " does not exist");
      return;
    }
    check_counts(in, texture_destination_count(mode), texture_source_count(mode));
    if (in.dst.size() != texture_destination_count(mode) || in.src.size() != texture_source_count(mode)) return;
    const bool int_sources = mode == TextureMode::Fetch || mode == TextureMode::Size;
    for (std::size_t i = 0; i < in.src.size(); ++i)
      check_reg(in.src[i], int_sources ? Type::Int : Type::Float, "operand " + std::to_string(i + 1), in.loc, &in);
    for (Reg r : in.dst) check_reg(r, mode == TextureMode::Size ? Type::Int : Type::Float, "the destination", in.loc, &in);
  }

  void check_noise(const Instruction& in) {
    if (in.imm >= program_.noise_sites.size()) {
      error(in.loc, "noise site " + std::to_string(in.imm) + " does not exist");
      return;
    }
    const NoiseSite& site = program_.noise_sites[in.imm];
    if (site.dims < 1 || site.dims > 4) {
      error(in.loc, "noise dims must be 1 to 4");
      return;
    }
    check_counts(in, site.destination_count(), site.source_count());
    if (in.dst.size() != site.destination_count() || in.src.size() != site.source_count()) return;
    for (Reg reg : in.dst) check_reg(reg, Type::Float, "the destination", in.loc, &in);
    for (std::size_t i = 0; i < in.src.size(); ++i) {
      const bool is_int = i == site.dims || i >= site.dims + static_cast<std::size_t>(kNoiseConfigCount);  // seed, periods
      check_reg(in.src[i], is_int ? Type::Int : Type::Float, "operand " + std::to_string(i + 1), in.loc, &in);
    }
  }

  void check_spline(const Instruction& in) {
    const std::uint32_t k = in.imm;
    if (k != 1 && k != 3 && k != 4) {
      error(in.loc, "spline components must be 1, 3 or 4, got " + std::to_string(k));
      return;
    }
    if (in.dst.size() != k || in.src.empty() || (in.src.size() - 1) % k != 0 || (in.src.size() - 1) / k < 4) {
      error(in.loc, "spline with " + std::to_string(k) + " components takes " + std::to_string(k) +
                        " destinations and 1 + k * n sources with n >= 4 knots");
      return;
    }
    for (Reg reg : in.dst) check_reg(reg, Type::Float, "the destination", in.loc, &in);
    for (Reg reg : in.src) check_reg(reg, Type::Float, "an operand", in.loc, &in);
  }

  const Program& program_;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace

std::vector<Diagnostic> verify(const Program& program) { return Verifier(program).run(); }

}  // namespace proctex::ir
