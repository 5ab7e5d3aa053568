#include "proctex/ir/assembler.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "proctex/ir/printer.h"

namespace proctex::ir {

namespace {

struct Token {
  std::string_view text;
  std::uint32_t column;  // 1-based
};

// Splits a line into words; ',' '=' separate and '=' is a token of its own. A '{...}' group
// stays attached to the word before it. ';' starts a comment.
std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ';') break;
    if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    if (c == '=') {
      ++i;
    } else if (c == '"') {
      ++i;
      while (i < line.size() && line[i] != '"') i += line[i] == '\\' ? 2 : 1;
      if (i < line.size()) ++i;
    } else {
      int depth = 0;
      while (i < line.size()) {
        const char d = line[i];
        if (d == '{') ++depth;
        if (d == '}') --depth;
        if (depth == 0 && (d == ' ' || d == '\t' || d == ',' || d == ';' || d == '=' || d == '\r'))
          break;
        ++i;
      }
    }
    tokens.push_back({line.substr(start, i - start), static_cast<std::uint32_t>(start + 1)});
  }
  return tokens;
}

// An error on the line being read; caught per line so that every bad line is reported.
struct LineError {
  LineError(std::uint32_t at_column, std::string text) : column(at_column), message(std::move(text)) {}
  std::uint32_t column;
  std::string message;
};

template <typename T>
bool parse_number(std::string_view text, T& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

std::optional<std::uint32_t> parse_constant(Type type, std::string_view text) {
  switch (type) {
    case Type::Bool:
      if (text == "true") return 1u;
      if (text == "false") return 0u;
      return std::nullopt;
    case Type::Int: {
      std::int64_t value = 0;
      if (!parse_number(text, value) || value < std::numeric_limits<std::int32_t>::min() ||
          value > std::numeric_limits<std::int32_t>::max())
        return std::nullopt;
      return static_cast<std::uint32_t>(static_cast<std::int32_t>(value));
    }
    case Type::Float: {
      if (text == "nan") return float_bits(std::numeric_limits<float>::quiet_NaN());
      if (text == "inf") return float_bits(std::numeric_limits<float>::infinity());
      if (text == "-inf") return float_bits(-std::numeric_limits<float>::infinity());
      float value = 0.0f;
      if (!parse_number(text, value)) return std::nullopt;
      return float_bits(value);
    }
  }
  return std::nullopt;
}

class Assembler {
 public:
  AssembleOutput run(std::string_view text) {
    std::uint32_t line_number = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      ++line_number;
      line_ = line_number;
      try {
        parse_line(tokenize(text.substr(start, end - start)));
      } catch (const LineError& error) {
        diagnostics_.push_back({Severity::Error, {line_, error.column}, error.message});
      }
      start = end + 1;
    }
    finish();
    AssembleOutput output;
    output.diagnostics = std::move(diagnostics_);
    if (!has_errors(output.diagnostics)) output.program = std::move(program_);
    return output;
  }

 private:
  void parse_line(const std::vector<Token>& tokens) {
    if (tokens.empty()) return;
    const std::string_view word = tokens[0].text;
    if (word == "source") return parse_source(tokens);
    if (word == "input") return parse_input(tokens);
    if (word == "field") return parse_field(tokens);
    if (word == "param") return parse_param(tokens);
    if (word == "output") return parse_output(tokens);
    if (word == "texture" && tokens.size() == 2) {
      for (const TextureSlot& t : program_.textures)
        if (t.name == tokens[1].text) throw LineError(tokens[1].column, "texture '" + std::string(t.name) + "' declared twice");
      program_.textures.push_back({std::string(tokens[1].text), {}});
      return;
    }
    if (word == "discard" && tokens.size() == 2 && tokens[1].text.starts_with('%')) {
      program_.discard = reg(tokens[1], Type::Bool);
      return;
    }
    if (word == "name") return parse_name(tokens);
    if (tokens.size() == 1 && word.size() > 2 && word[0] == 'L' && word.back() == ':') {
      Instruction& in = program_.emit(Op::Label, {}, {}, label(tokens[0], true));
      in.loc = {};
      return;
    }
    parse_instruction(tokens);
  }

  void parse_source(const std::vector<Token>& tokens) {
    if (tokens.size() != 2 || tokens[1].text.size() < 2 || tokens[1].text[0] != '"')
      throw LineError(tokens[0].column, "expected: source \"NAME\"");
    std::string name;
    const std::string_view quoted = tokens[1].text.substr(1, tokens[1].text.size() - 2);
    for (std::size_t i = 0; i < quoted.size(); ++i) {
      if (quoted[i] == '\\' && i + 1 < quoted.size()) ++i;
      name += quoted[i];
    }
    program_.source_name = name;
  }

  void parse_input(const std::vector<Token>& tokens) {
    if (tokens.size() != 3) throw LineError(tokens[0].column, "expected: input %REG NAME.COMPONENT");
    const std::string_view binding = tokens[2].text;
    const std::size_t dot = binding.find('.');
    const InputInfo* info = dot == std::string_view::npos ? nullptr : find_input(binding.substr(0, dot));
    if (!info) throw LineError(tokens[2].column, "unknown input '" + std::string(binding) + "'");
    const std::string_view component = binding.substr(dot + 1);
    const std::size_t index = std::string_view("xyzw").find(component);
    if (component.size() != 1 || index == std::string_view::npos ||
        static_cast<int>(index) >= info->components)
      throw LineError(tokens[2].column, "input '" + std::string(info->name) + "' has no component '" +
                                            std::string(component) + "'");
    program_.inputs.push_back(
        {std::string(info->name), static_cast<int>(index), reg(tokens[1], Type::Float)});
  }

  void parse_field(const std::vector<Token>& tokens) {
    if (tokens.size() != 3) throw LineError(tokens[0].column, "expected: field %REG NAME");
    const std::string_view name = tokens[2].text;
    if (find_input(name))
      throw LineError(tokens[2].column, "'" + std::string(name) +
                                            "' is a built-in input; bind it with: input %REG " +
                                            std::string(name) + ".x");
    if (!valid_field_name(name))
      throw LineError(tokens[2].column, "bad field name '" + std::string(name) + "'");
    for (const FieldBinding& field : program_.fields)
      if (field.name == name) throw LineError(tokens[2].column, "field '" + std::string(name) + "' bound twice");
    const Reg r = reg(tokens[1], Type::Float);
    if (program_.regs[r].type != Type::Float)
      throw LineError(tokens[1].column, "field '" + std::string(name) + "' needs a float register (%N:f)");
    program_.fields.push_back({std::string(name), r});
  }

  void parse_param(const std::vector<Token>& tokens) {
    std::size_t equals = 0;
    while (equals < tokens.size() && tokens[equals].text != "=") ++equals;
    if (tokens.size() < 4 || equals == tokens.size() || equals < 4)
      throw LineError(tokens[0].column, "expected: param TYPE NAME %REG... = VALUE...");
    Parameter param;
    param.type = tokens[1].text;
    param.name = tokens[2].text;
    param.loc = {line_, tokens[0].column};
    const Type type = param.type.starts_with('i') ? Type::Int
                      : param.type.starts_with('b') ? Type::Bool
                                                    : Type::Float;
    for (std::size_t i = 3; i < equals; ++i) param.regs.push_back(reg(tokens[i], type));
    if (tokens.size() - equals - 1 != param.regs.size())
      throw LineError(tokens[equals].column, "parameter '" + param.name + "' has " +
                                                 std::to_string(param.regs.size()) +
                                                 " registers but " +
                                                 std::to_string(tokens.size() - equals - 1) +
                                                 " default values");
    for (std::size_t i = equals + 1; i < tokens.size(); ++i) {
      const auto bits = parse_constant(type, tokens[i].text);
      if (!bits) throw LineError(tokens[i].column, "bad default value '" + std::string(tokens[i].text) + "'");
      param.defaults.push_back(*bits);
    }
    program_.params.push_back(std::move(param));
  }

  void parse_output(const std::vector<Token>& tokens) {
    if (tokens.size() < 4) throw LineError(tokens[0].column, "expected: output ROLE NAME %REG...");
    Output output;
    const std::string_view role = tokens[1].text;
    if (role == "color") output.role = OutputRole::Color;
    else if (role == "normal") output.role = OutputRole::Normal;
    else if (role == "opacity") output.role = OutputRole::Opacity;
    else if (role == "other") output.role = OutputRole::Other;
    else throw LineError(tokens[1].column, "unknown output role '" + std::string(role) +
                                               "' (color, normal, opacity, other)");
    output.name = tokens[2].text;
    for (std::size_t i = 3; i < tokens.size(); ++i) output.regs.push_back(reg(tokens[i], Type::Float));
    program_.outputs.push_back(std::move(output));
  }

  void parse_name(const std::vector<Token>& tokens) {
    if (tokens.size() != 3) throw LineError(tokens[0].column, "expected: name %REG TEXT");
    const Reg r = reg(tokens[1], std::nullopt);
    program_.regs[r].name = tokens[2].text;
  }

  // "%12" or "%12:f". A type letter declares the register's type (upper case: uniform, which the
  // uniform pass recomputes anyway); `expected` is the type the context needs, if it knows it.
  Reg reg(const Token& token, std::optional<Type> expected) {
    const std::string_view text = token.text;
    if (!text.starts_with('%')) throw LineError(token.column, "expected a register, got '" + std::string(text) + "'");
    const std::size_t colon = text.find(':');
    std::uint32_t index = 0;
    if (!parse_number(text.substr(1, colon == std::string_view::npos ? std::string_view::npos : colon - 1), index) ||
        index > 1'000'000)
      throw LineError(token.column, "bad register '" + std::string(text) + "'");
    if (index >= program_.regs.size()) {
      program_.regs.resize(index + 1);
      declared_.resize(index + 1, false);
    }
    if (colon != std::string_view::npos) {
      const std::string_view letter = text.substr(colon + 1);
      std::optional<Type> type;
      if (letter == "f" || letter == "F") type = Type::Float;
      if (letter == "i" || letter == "I") type = Type::Int;
      if (letter == "b" || letter == "B") type = Type::Bool;
      if (!type) throw LineError(token.column, "bad register type '" + std::string(letter) + "' (f, i or b)");
      if (declared_[index] && program_.regs[index].type != *type)
        throw LineError(token.column, "register %" + std::to_string(index) + " was declared with another type");
      program_.regs[index].type = *type;
      declared_[index] = true;
    } else if (!declared_[index] && expected) {
      program_.regs[index].type = *expected;
      declared_[index] = true;
    }
    if (!declared_[index]) pending_.push_back({index, {line_, token.column}});
    return index;
  }

  std::uint32_t label(const Token& token, bool definition) {
    std::string_view text = token.text;
    if (definition) text.remove_suffix(1);
    std::uint32_t id = 0;
    if (!text.starts_with('L') || !parse_number(text.substr(1), id) || id > 1'000'000)
      throw LineError(token.column, "bad label '" + std::string(token.text) + "'");
    program_.label_count = std::max(program_.label_count, id + 1);
    if (definition) {
      if (defined_labels_.count(id)) throw LineError(token.column, "label L" + std::to_string(id) + " defined twice");
      defined_labels_[id] = line_;
    } else if (!used_labels_.count(id)) {
      used_labels_[id] = {line_, token.column};
    }
    return id;
  }

  std::uint32_t number_after_hash(const Token& token) {
    std::uint32_t id = 0;
    if (!token.text.starts_with('#') || !parse_number(token.text.substr(1), id) || id > 1'000'000)
      throw LineError(token.column, "expected a loop id like #0, got '" + std::string(token.text) + "'");
    program_.loop_count = std::max(program_.loop_count, id + 1);
    return id;
  }

  static std::map<std::string_view, std::string_view> attributes(const Token& token, std::string_view group) {
    std::map<std::string_view, std::string_view> result;
    std::size_t i = 0;
    while (i < group.size()) {
      while (i < group.size() && group[i] == ' ') ++i;
      const std::size_t start = i;
      while (i < group.size() && group[i] != ' ') ++i;
      const std::string_view item = group.substr(start, i - start);
      if (item.empty()) continue;
      const std::size_t eq = item.find('=');
      if (eq == std::string_view::npos) throw LineError(token.column, "bad attribute '" + std::string(item) + "'");
      result[item.substr(0, eq)] = item.substr(eq + 1);
    }
    return result;
  }

  template <typename Enum>
  static Enum named(const Token& token, std::string_view key, std::string_view value, int count,
                    std::string_view (*name)(Enum)) {
    for (int i = 0; i < count; ++i)
      if (name(static_cast<Enum>(i)) == value) return static_cast<Enum>(i);
    throw LineError(token.column, "bad " + std::string(key) + " '" + std::string(value) + "'");
  }

  NoiseSite noise_site(const Token& token, std::string_view group) {
    NoiseSite site;
    for (auto [key, value] : attributes(token, group)) {
      if (key == "basis") site.basis = named(token, key, value, 7, noise_basis_name);
      else if (key == "fractal") site.fractal = named(token, key, value, 5, noise_fractal_name);
      else if (key == "cell") site.cell = named(token, key, value, 4, noise_cell_name);
      else if (key == "metric") site.metric = named(token, key, value, 3, noise_metric_name);
      else if (key == "dims" && (value == "1" || value == "2" || value == "3" || value == "4"))
        site.dims = static_cast<std::uint8_t>(value[0] - '0');
      else if (key == "gradient" && (value == "0" || value == "1")) site.gradient = value == "1";
      else if (key == "periodic" && (value == "0" || value == "1")) site.periodic = value == "1";
      else throw LineError(token.column, "bad noise attribute '" + std::string(key) + "=" + std::string(value) + "'");
    }
    return site;
  }

  void parse_instruction(const std::vector<Token>& tokens) {
    std::size_t equals = 0;
    while (equals < tokens.size() && tokens[equals].text != "=") ++equals;
    const bool has_dst = equals < tokens.size();
    const std::size_t op_index = has_dst ? equals + 1 : 0;
    if (op_index >= tokens.size()) throw LineError(tokens.back().column, "expected an op after '='");
    const Token& op_token = tokens[op_index];
    std::string_view op_name = op_token.text;
    std::string_view group;
    if (const std::size_t brace = op_name.find('{'); brace != std::string_view::npos) {
      if (!op_name.ends_with('}')) throw LineError(op_token.column, "unclosed '{'");
      group = op_name.substr(brace + 1, op_name.size() - brace - 2);
      op_name = op_name.substr(0, brace);
    }
    const auto op = parse_op(op_name);
    if (!op) throw LineError(op_token.column, "unknown op '" + std::string(op_name) + "'");
    const OpInfo& info = op_info(*op);
    Instruction in;
    in.op = *op;
    std::vector<Token> operands(tokens.begin() + static_cast<std::ptrdiff_t>(op_index) + 1, tokens.end());
    if (!operands.empty() && operands.back().text.starts_with('@')) {
      const std::string_view loc = operands.back().text.substr(1);
      const std::size_t colon = loc.find(':');
      if (colon == std::string_view::npos || !parse_number(loc.substr(0, colon), in.loc.line) ||
          !parse_number(loc.substr(colon + 1), in.loc.column))
        throw LineError(operands.back().column, "bad location '" + std::string(operands.back().text) + "' (@LINE:COLUMN)");
      operands.pop_back();
    }
    if (has_dst)
      for (std::size_t i = 0; i < equals; ++i) {
        std::optional<Type> type;
        if (info.dst_types.size() > i && info.dst_types[i] != 'x' && info.dst_types[i] != '*')
          type = info.dst_types[i] == 'f' ? Type::Float : info.dst_types[i] == 'i' ? Type::Int : Type::Bool;
        if (*op == Op::Noise || *op == Op::Spline) type = Type::Float;
        in.dst.push_back(reg(tokens[i], type));
      }
    if (*op == Op::Noise) {
      in.imm = static_cast<std::uint32_t>(program_.noise_sites.size());
      program_.noise_sites.push_back(noise_site(op_token, group));
    } else if (*op == Op::Spline) {
      auto attrs = attributes(op_token, group);
      if (!attrs.count("components") || !parse_number(attrs["components"], in.imm))
        throw LineError(op_token.column, "spline needs {components=K}");
    } else if (*op == Op::Texture) {
      auto attrs = attributes(op_token, group);
      std::uint32_t slot = 0;
      while (slot < program_.textures.size() && program_.textures[slot].name != attrs["slot"]) ++slot;
      if (slot == program_.textures.size())
        throw LineError(op_token.column, "texture needs {slot=NAME mode=MODE} with a declared texture NAME");
      in.imm = texture_imm(slot, named(op_token, "mode", attrs["mode"], kTextureModeCount, texture_mode_name));
    } else if (!group.empty()) {
      throw LineError(op_token.column, "op '" + std::string(op_name) + "' takes no attributes");
    }
    std::size_t count = operands.size();
    const bool takes_label = *op == Op::Jump || *op == Op::BranchNone || *op == Op::BranchAny ||
                             *op == Op::Label;
    const bool takes_loop = *op == Op::LoopBegin || *op == Op::LoopTick;
    if (takes_label || takes_loop || *op == Op::Const) {
      if (count == 0) throw LineError(op_token.column, "op '" + std::string(op_name) + "' needs an operand");
      const Token& last = operands.back();
      if (takes_label) in.imm = label(last, false);
      if (takes_loop) in.imm = number_after_hash(last);
      if (*op == Op::Const) {
        if (in.dst.size() != 1) throw LineError(op_token.column, "const has one destination");
        if (!declared_[in.dst[0]]) throw LineError(tokens[0].column, "the destination of const needs a type (%N:f, :i or :b)");
        const auto bits = parse_constant(program_.regs[in.dst[0]].type, last.text);
        if (!bits) throw LineError(last.column, "bad constant '" + std::string(last.text) + "'");
        in.imm = *bits;
      }
      --count;
    }
    for (std::size_t i = 0; i < count; ++i) {
      std::optional<Type> type;
      if (info.src_types.size() > i && info.src_types[i] != 'x' && info.src_types[i] != '*')
        type = info.src_types[i] == 'f' ? Type::Float : info.src_types[i] == 'i' ? Type::Int : Type::Bool;
      in.src.push_back(reg(operands[i], type));
    }
    program_.code.push_back(std::move(in));
  }

  void finish() {
    for (const auto& [index, loc] : pending_)
      if (!declared_[index])
        diagnostics_.push_back({Severity::Error, loc, "register %" + std::to_string(index) +
                                                          " has no type (write %N:f, :i or :b at its first mention)"});
    for (const auto& [id, loc] : used_labels_)
      if (!defined_labels_.count(id))
        diagnostics_.push_back({Severity::Error, loc, "label L" + std::to_string(id) + " is not defined"});
  }

  Program program_;
  std::vector<bool> declared_;
  std::vector<std::pair<Reg, SourceLoc>> pending_;
  std::map<std::uint32_t, std::uint32_t> defined_labels_;
  std::map<std::uint32_t, SourceLoc> used_labels_;
  std::vector<Diagnostic> diagnostics_;
  std::uint32_t line_ = 0;
};

}  // namespace

AssembleOutput assemble(std::string_view text) { return Assembler().run(text); }

}  // namespace proctex::ir
