#include "proctex/ir/printer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <vector>

namespace proctex::ir {

std::string_view output_role_name(OutputRole role) {
  switch (role) {
    case OutputRole::Color: return "color";
    case OutputRole::Normal: return "normal";
    case OutputRole::Opacity: return "opacity";
    case OutputRole::Other: return "other";
  }
  return "other";
}

std::string_view noise_basis_name(NoiseBasis basis) {
  static constexpr std::string_view kNames[] = {"white",    "value",         "value-linear",
                                                "gradient", "value-gradient", "simplex",
                                                "cellular"};
  return kNames[static_cast<int>(basis)];
}

std::string_view noise_fractal_name(NoiseFractal fractal) {
  static constexpr std::string_view kNames[] = {"none", "fbm", "turbulence", "ridged", "hybrid"};
  return kNames[static_cast<int>(fractal)];
}

std::string_view noise_cell_name(NoiseCellReturn cell) {
  static constexpr std::string_view kNames[] = {"f1", "f2", "f2-f1", "cell-id"};
  return kNames[static_cast<int>(cell)];
}

std::string_view noise_metric_name(NoiseMetric metric) {
  static constexpr std::string_view kNames[] = {"euclidean", "manhattan", "chebyshev"};
  return kNames[static_cast<int>(metric)];
}

std::string constant_text(Type type, std::uint32_t bits) {
  switch (type) {
    case Type::Bool: return bits ? "true" : "false";
    case Type::Int: return std::to_string(static_cast<std::int32_t>(bits));
    case Type::Float: {
      const float value = bits_float(bits);
      if (std::isnan(value)) return "nan";
      if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
      // The shortest text that reads back as the same float: 0.6, not 0.600000024.
      char text[32];
      for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(value));
        if (std::strtof(text, nullptr) == value) break;
      }
      return text;
    }
  }
  return "?";
}

namespace {

// prefix followed by a number. (Built by appending: GCC 12 warns falsely (-Wrestrict) about
// `"x" + std::to_string(n)`.)
std::string tagged(char prefix, std::uint64_t number) {
  std::string text(1, prefix);
  text += std::to_string(number);
  return text;
}

void append(std::string& out, std::initializer_list<std::string_view> parts) {
  for (std::string_view part : parts) out += part;
}

// Prints registers, typing each at its first mention.
class RegisterWriter {
 public:
  explicit RegisterWriter(const Program& program)
      : program_(program), typed_(program.regs.size(), false) {}

  std::string typed(Reg reg) {
    std::string text = tagged('%', reg);
    if (reg >= program_.regs.size()) return text;
    if (!typed_[reg]) {
      typed_[reg] = true;
      const RegisterInfo& info = program_.regs[reg];
      char letter = type_letter(info.type);
      if (info.uniform) letter = static_cast<char>(letter - 'a' + 'A');
      text += ':';
      text += letter;
    }
    return text;
  }
  static std::string plain(Reg reg) { return tagged('%', reg); }

 private:
  const Program& program_;
  std::vector<bool> typed_;
};

std::string label_text(std::uint32_t id) { return tagged('L', id); }

std::string noise_attributes(const NoiseSite& site) {
  std::string text = "{basis=" + std::string(noise_basis_name(site.basis));
  text += " fractal=" + std::string(noise_fractal_name(site.fractal));
  text += " dims=" + std::to_string(site.dims);
  if (site.gradient) text += " gradient=1";
  if (site.periodic) text += " periodic=1";
  if (site.basis == NoiseBasis::Cellular) {
    text += " cell=" + std::string(noise_cell_name(site.cell));
    text += " metric=" + std::string(noise_metric_name(site.metric));
  }
  return text + "}";
}

std::string instruction_text(const Program& program, const Instruction& in,
                             RegisterWriter& writer) {
  std::string text;
  const OpInfo& info = op_info(in.op);
  if (in.op == Op::Label) return label_text(in.imm) + ":";
  text = "  ";
  for (std::size_t i = 0; i < in.dst.size(); ++i) {
    if (i) text += ", ";
    text += writer.typed(in.dst[i]);
  }
  if (!in.dst.empty()) text += " = ";
  text += info.name;
  if (in.op == Op::Noise) {
    if (in.imm < program.noise_sites.size()) text += noise_attributes(program.noise_sites[in.imm]);
    else text += "{site=" + std::to_string(in.imm) + "}";
  } else if (in.op == Op::Spline) {
    text += "{components=" + std::to_string(in.imm) + "}";
  } else if (in.op == Op::Texture) {
    const std::uint32_t slot = texture_slot(in.imm);
    const int mode = static_cast<int>(texture_mode(in.imm));
    text += "{slot=" + (slot < program.textures.size() ? program.textures[slot].name : "#" + std::to_string(slot)) +
            " mode=" + (mode < kTextureModeCount ? std::string(texture_mode_name(texture_mode(in.imm))) : std::to_string(mode)) + "}";
  }
  bool first = true;
  auto separator = [&] {
    text += first ? " " : ", ";
    first = false;
  };
  for (Reg reg : in.src) {
    separator();
    text += RegisterWriter::plain(reg);
  }
  switch (in.op) {
    case Op::Const: {
      const Type type = in.dst.empty() || in.dst[0] >= program.regs.size()
                            ? Type::Float
                            : program.regs[in.dst[0]].type;
      separator();
      text += constant_text(type, in.imm);
      break;
    }
    case Op::Jump:
    case Op::BranchNone:
    case Op::BranchAny:
      separator();
      text += label_text(in.imm);
      break;
    case Op::LoopBegin:
    case Op::LoopTick:
      separator();
      text += tagged('#', in.imm);
      break;
    default: break;
  }
  return text;
}

std::string with_location(std::string text, SourceLoc loc) {
  if (loc.line == 0) return text;
  if (text.size() < 40) text.resize(40, ' ');
  else text += ' ';
  text += tagged('@', loc.line);
  text += tagged(':', loc.column);
  return text;
}

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string print_instruction(const Program& program, const Instruction& instruction) {
  RegisterWriter writer(program);
  std::string text = instruction_text(program, instruction, writer);
  return text.starts_with("  ") ? text.substr(2) : text;
}

std::string print(const Program& program) {
  RegisterWriter writer(program);
  std::string out = "; proctex IR\n";
  if (!program.source_name.empty()) out += "source " + quoted(program.source_name) + "\n";
  for (const InputBinding& input : program.inputs) {
    const char component[2] = {"xyzw"[input.component & 3], 0};
    append(out, {"input ", writer.typed(input.reg), " ", input.name, ".", component, "\n"});
  }
  for (const FieldBinding& field : program.fields)
    append(out, {"field ", writer.typed(field.reg), " ", field.name, "\n"});
  for (const Parameter& param : program.params) {
    append(out, {"param ", param.type, " ", param.name});
    for (Reg reg : param.regs) append(out, {" ", writer.typed(reg)});
    out += " =";
    for (std::size_t i = 0; i < param.defaults.size(); ++i) {
      const Type type = i < param.regs.size() && param.regs[i] < program.regs.size()
                            ? program.regs[param.regs[i]].type
                            : Type::Float;
      append(out, {" ", constant_text(type, param.defaults[i])});
    }
    out += "\n";
  }
  for (const TextureSlot& texture : program.textures) append(out, {"texture ", texture.name, "\n"});
  for (const Output& output : program.outputs) {
    append(out, {"output ", output_role_name(output.role), " ", output.name});
    for (Reg reg : output.regs) append(out, {" ", writer.typed(reg)});
    out += "\n";
  }
  if (program.discard) append(out, {"discard ", writer.typed(*program.discard), "\n"});
  for (std::size_t reg = 0; reg < program.regs.size(); ++reg)
    if (!program.regs[reg].name.empty())
      {
      out += "name ";
      out += tagged('%', reg);
      out += " " + program.regs[reg].name + "\n";
    }
  for (const Instruction& instruction : program.code)
    out += with_location(instruction_text(program, instruction, writer), instruction.loc) + "\n";
  return out;
}

}  // namespace proctex::ir
