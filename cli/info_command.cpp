// proctex info TEX.ptl [--json]: what a texture reads (inputs: the built-in ones, then its
// surface fields), writes (outputs) and takes (uniforms, with types and defaults).
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli/commands.h"
#include "cli/texture_loading.h"
#include "proctex/ir/conventions.h"
#include "proctex/ir/printer.h"
#include "proctex/texture/parameters.h"

namespace proctex::cli {

namespace {

struct InfoArgs {
  std::string path;
  bool json = false;
};

// The built-in inputs in their table's order, then the surface fields in declaration order.
std::vector<std::string> input_names(const ir::Program& program) {
  std::vector<std::string> names;
  for (const ir::InputInfo& known : ir::known_inputs())
    for (const ir::InputBinding& input : program.inputs)
      if (input.name == known.name) {
        names.emplace_back(known.name);
        break;
      }
  for (const ir::FieldBinding& field : program.fields) names.push_back(field.name);
  return names;
}

void print_info(const InfoArgs& a) {
  const auto texture = load_texture(a.path);
  const ir::Program& program = texture->program();
  if (a.json) {
    nlohmann::json info;
    info["file"] = a.path;
    info["inputs"] = input_names(program);
    info["fields"] = texture->field_inputs();  // the inputs a caller supplies by name
    info["outputs"] = nlohmann::json::array();
    for (const ir::Output& output : program.outputs)
      info["outputs"].push_back({{"name", output.name},
                                 {"role", ir::output_role_name(output.role)},
                                 {"components", output.regs.size()}});
    info["uniforms"] = nlohmann::json::array();
    for (const ir::Parameter& parameter : program.params) {
      nlohmann::json defaults = nlohmann::json::array();
      for (std::size_t i = 0; i < parameter.defaults.size(); ++i) {
        const ir::Type type = program.regs[parameter.regs[i]].type;
        const std::uint32_t bits = parameter.defaults[i];
        if (type == ir::Type::Float) defaults.push_back(ir::bits_float(bits));
        else if (type == ir::Type::Int) defaults.push_back(static_cast<std::int32_t>(bits));
        else defaults.push_back(bits != 0);
      }
      nlohmann::json u = {{"name", parameter.name}, {"type", parameter.type}, {"default", defaults}};
      if (ir::bound_convention(parameter)) u["convention"] = true;
      info["uniforms"].push_back(u);
    }
    info["textures"] = nlohmann::json::array();  // sampler2D uniforms, bound with --set NAME=IMAGE
    for (const ir::TextureSlot& slot : program.textures) info["textures"].push_back(slot.name);
    std::printf("%s\n", info.dump(2).c_str());
    return;
  }
  std::printf("%s\n", a.path.c_str());
  std::string inputs;
  const std::vector<std::string> fields = texture->field_inputs();
  for (const std::string& name : input_names(program)) {
    inputs += (inputs.empty() ? "" : ", ") + name;
    if (std::find(fields.begin(), fields.end(), name) != fields.end()) inputs += " (surface field)";
  }
  std::printf("  inputs:   %s\n", inputs.empty() ? "none" : inputs.c_str());
  for (const ir::Output& output : program.outputs)
    std::printf("  output:   %s (%s, %zu components)\n", output.name.c_str(),
                std::string(ir::output_role_name(output.role)).c_str(), output.regs.size());
  for (const ir::Parameter& parameter : program.params) {
    if (ir::bound_convention(parameter)) {
      std::printf("  uniform:  %s %s (bound from the frame, as its tool does)\n", parameter.type.c_str(),
                  parameter.name.c_str());
      continue;
    }
    std::printf("  uniform:  %s %s = %s\n", parameter.type.c_str(), parameter.name.c_str(),
                texture::default_text(program, parameter).c_str());
  }
  for (const ir::TextureSlot& slot : program.textures)
    std::printf("  uniform:  sampler2D %s (an image: --set %s=IMAGE[:repeat|clamp|mirror])\n", slot.name.c_str(),
                slot.name.c_str());
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", "list a texture's inputs, outputs and uniforms");
  cmd->add_option("TEXTURE", args->path, "PTL program (.ptl) or IR (.ir)")->required();
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->callback([args] { print_info(*args); });
}

}  // namespace proctex::cli
