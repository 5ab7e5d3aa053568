#include "proctex/texture/parameters.h"

#include <charconv>

#include "proctex/base/error.h"
#include "proctex/ir/printer.h"
#include "proctex/texture/conventions.h"
#include "proctex/texture/image_texture.h"

namespace proctex::texture {

std::string default_text(const ir::Program& program, const ir::Parameter& parameter) {
  std::string text;
  for (std::size_t i = 0; i < parameter.defaults.size(); ++i) {
    if (i) text += ',';
    const ir::Type type = i < parameter.regs.size() ? program.regs[parameter.regs[i]].type
                                                    : ir::Type::Float;
    // Bools print as 0 and 1 here, so that the text is also valid --set syntax.
    text += type == ir::Type::Bool ? std::to_string(parameter.defaults[i])
                                   : ir::constant_text(type, parameter.defaults[i]);
  }
  return text;
}

std::string describe_uniforms(const ir::Program& program) {
  if (program.params.empty() && program.textures.empty()) return "none";
  std::string text;
  for (const ir::TextureSlot& slot : program.textures) text += (text.empty() ? "" : ", ") + slot.name + " (sampler2D: IMAGE[:repeat|clamp|mirror])";
  for (const ir::Parameter& parameter : program.params) {
    if (!text.empty()) text += ", ";
    text += parameter.name + " (" + parameter.type + ", default " +
            default_text(program, parameter) + ")";
  }
  return text;
}

namespace {

const ir::Parameter* find_parameter(const ir::Program& program, std::string_view name) {
  for (const ir::Parameter& parameter : program.params)
    if (parameter.name == name) return &parameter;
  return nullptr;
}

std::vector<double> parse_components(std::string_view text) {
  std::vector<double> values;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item =
        text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    double value = 0.0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || error != std::errc() || end != item.data() + item.size())
      throw UserError("'" + std::string(item) + "' is not a number (write VALUE or V1,V2,...)");
    values.push_back(value);
    if (comma == std::string_view::npos) return values;
    start = comma + 1;
  }
}

}  // namespace

void apply_setting(vm::ParameterValues& values, const std::string& setting) {
  const ir::Program& program = values.executable().program();
  const std::size_t equals = setting.find('=');
  if (equals == std::string::npos || equals == 0)
    throw UserError("expected NAME=VALUE; the uniforms are " + describe_uniforms(program));
  const std::string name = setting.substr(0, equals);
  for (const ir::TextureSlot& slot : program.textures)
    if (slot.name == name) {
      try {
        values.set_texture(name, load_image_texture(setting.substr(equals + 1)));
        bind_channel_resolution(values, name);
      } catch (const UserError& e) {
        throw UserError(std::string(e.what()) + " (sampler2D '" + name + "', line " + std::to_string(slot.loc.line) + ")");
      }
      return;
    }
  const ir::Parameter* parameter = find_parameter(program, name);
  if (!parameter)
    throw UserError("the texture has no uniform '" + name + "'; its uniforms are " +
                    describe_uniforms(program));
  const std::vector<double> components = parse_components(std::string_view(setting).substr(equals + 1));
  if (components.size() != parameter->regs.size())
    throw UserError("'" + name + "' is a " + parameter->type + " with " +
                    std::to_string(parameter->regs.size()) + " component(s), got " +
                    std::to_string(components.size()) + "; the uniforms are " +
                    describe_uniforms(program));
  values.set(name, components);
}

void apply_settings(vm::ParameterValues& values, const std::vector<std::string>& settings) {
  for (const std::string& setting : settings) {
    try {
      apply_setting(values, setting);
    } catch (const UserError& e) {
      throw UserError("--set " + setting + ": " + e.what());
    }
  }
}

}  // namespace proctex::texture
