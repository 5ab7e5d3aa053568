#include "proctex/ir/program.h"

#include <array>
#include <bit>

namespace proctex::ir {

namespace {

constexpr std::array<OpInfo, kOpCount> kOpTable = {{
#define PROCTEX_IR_INFO(id, text, dst, src, flags) {text, dst, src, flags},
    PROCTEX_IR_OPS(PROCTEX_IR_INFO)
#undef PROCTEX_IR_INFO
}};

}  // namespace

const OpInfo& op_info(Op op) { return kOpTable[static_cast<std::size_t>(op)]; }

std::optional<Op> parse_op(std::string_view name) {
  for (std::size_t i = 0; i < kOpTable.size(); ++i)
    if (kOpTable[i].name == name) return static_cast<Op>(i);
  return std::nullopt;
}

char type_letter(Type type) {
  switch (type) {
    case Type::Float: return 'f';
    case Type::Int: return 'i';
    case Type::Bool: return 'b';
  }
  return '?';
}

const std::vector<InputInfo>& known_inputs() {
  static const std::vector<InputInfo> inputs = {
      {"P", 3, true},  {"N", 3, true}, {"uv", 2, true},
      {"Pref", 3, true}, {"I", 3, true}, {"time", 1, false},
      {"tile", 2, false}, {"C", 4, true}, {"Cd", 4, true},
      // gl_FragCoord's x and y (the language's vec4 has z = 0 and w = 1: no depth).
      {"gl_FragCoord", 2, true},
  };
  return inputs;
}

const InputInfo* find_input(std::string_view name) {
  for (const InputInfo& input : known_inputs())
    if (input.name == name) return &input;
  return nullptr;
}

bool valid_field_name(std::string_view name) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  // A component of a vector field: "color.x" .. "color.w".
  if (name.size() > 2 && name[name.size() - 2] == '.') {
    if (std::string_view("xyzw").find(name.back()) == std::string_view::npos) return false;
    name.remove_suffix(2);
  }
  if (name.empty() || !letter(name[0]) || find_input(name)) return false;
  for (char c : name)
    if (!letter(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

std::size_t texture_source_count(TextureMode mode) {
  switch (mode) {
    case TextureMode::Implicit: return 2;
    case TextureMode::Bias:
    case TextureMode::Lod:
    case TextureMode::Fetch: return 3;
    case TextureMode::Grad: return 6;
    case TextureMode::Size: return 1;
  }
  return 0;
}

std::size_t texture_destination_count(TextureMode mode) { return mode == TextureMode::Size ? 2 : 4; }

std::string_view texture_mode_name(TextureMode mode) {
  static constexpr std::string_view kNames[kTextureModeCount] = {"implicit", "bias", "lod", "grad", "fetch", "size"};
  return kNames[static_cast<int>(mode)];
}

Reg Program::add_register(Type type, std::string name) {
  regs.push_back(RegisterInfo{type, false, std::move(name)});
  return static_cast<Reg>(regs.size() - 1);
}

Instruction& Program::emit(Op op, std::vector<Reg> dst, std::vector<Reg> src, std::uint32_t imm,
                           SourceLoc loc) {
  code.push_back(Instruction{op, std::move(dst), std::move(src), imm, loc});
  return code.back();
}

std::uint32_t float_bits(float value) { return std::bit_cast<std::uint32_t>(value); }
float bits_float(std::uint32_t bits) { return std::bit_cast<float>(bits); }

}  // namespace proctex::ir
