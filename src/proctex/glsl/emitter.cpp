#include "proctex/glsl/emitter.h"

#include <algorithm>
#include <string>

#include "proctex/glsl/detail/control_flow.h"
#include "proctex/glsl/detail/glsl_text.h"
#include "proctex/glsl/detail/instruction_text.h"
#include "proctex/glsl/glsl_library.h"
#include "proctex/ir/conventions.h"

namespace proctex::glsl {

std::optional<Target> parse_target(std::string_view name) {
  if (name == "webgl2") return Target::WebGL2;
  if (name == "glsl330") return Target::Glsl330;
  if (name == "shadertoy") return Target::Shadertoy;
  return std::nullopt;
}

std::string_view target_name(Target target) {
  switch (target) {
    case Target::WebGL2: return "webgl2";
    case Target::Glsl330: return "glsl330";
    case Target::Shadertoy: return "shadertoy";
  }
  return "webgl2";
}

namespace {

using detail::float_literal;
using detail::reg_name;

// The first instruction that reads `reg`, for a message's position.
SourceLoc first_reader(const ir::Program& program, ir::Reg reg) {
  for (const ir::Instruction& in : program.code)
    if (std::find(in.src.begin(), in.src.end(), reg) != in.src.end()) return in.loc;
  return {};
}

void refuse_fields(const ir::Program& program) {
  if (program.fields.empty()) return;
  const ir::FieldBinding& field = program.fields.front();
  std::string name = field.name;
  if (name.size() > 2 && name[name.size() - 2] == '.') name.resize(name.size() - 2);
  throw GlslError(first_reader(program, field.reg),
                  "surface field '" + name +
                      "' cannot run on the GPU: its values live at a mesh's points, which only "
                      "`proctex render` and `proctex bake --mesh` supply");
}

// A parameter's type split into its element type and count: "vec2[3]" is vec2 x 3, "float" is
// float x 1 (count 0: not an array).
struct ParameterShape {
  std::string element;
  std::size_t count = 0;
};

ParameterShape shape_of(const ir::Parameter& param) {
  const std::string& t = param.type;
  const std::size_t bracket = t.find('[');
  if (bracket == std::string::npos || t.back() != ']') return {t, 0};
  return {t.substr(0, bracket), static_cast<std::size_t>(std::stoul(t.substr(bracket + 1)))};
}

// Component `i` of element `e`'s `element` type, after `base` names the element.
std::string element_component(const std::string& base, const std::string& element, std::size_t components,
                              std::size_t i) {
  if (components == 1) return base;
  if (element.starts_with("mat")) {
    const std::size_t rows = element == "mat2" ? 2 : element == "mat3" ? 3 : 4;
    return base + "[" + std::to_string(i / rows) + "][" + std::to_string(i % rows) + "]";
  }
  return base + "." + "xyzw"[i];
}

bool gpu_type(const std::string& t) {
  static const char* kTypes[] = {"float", "int", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4",
                                 "bvec2", "bvec3", "bvec4", "mat2", "mat3", "mat4"};
  for (const char* k : kTypes)
    if (t == k) return true;
  return false;
}

// The GLSL expression of component `i` of a parameter (scalar, vector, matrix or an array of
// them, as the IR stores it: element after element, each column-major).
std::string parameter_component(const ir::Parameter& param, std::size_t i) {
  if (param.name.starts_with("ptl_"))
    throw GlslError(param.loc, "uniform '" + param.name +
                                   "': names beginning with ptl_ are reserved for the GPU shader's own");
  const ParameterShape shape = shape_of(param);
  if (!gpu_type(shape.element))
    throw GlslError(param.loc, "uniform '" + param.name + "' of type " + param.type +
                                   " cannot be a GPU uniform (scalars, vectors, matrices and arrays of them can)");
  const std::size_t per = shape.count ? param.regs.size() / shape.count : param.regs.size();
  const std::string base = shape.count ? param.name + "[" + std::to_string(i / per) + "]" : param.name;
  return element_component(base, shape.element, per, i % per);
}

// A parameter's value (its default, or the bits given) as a GLSL constructor.
std::string parameter_value(const ir::Program& program, const ir::Parameter& param,
                            const std::vector<std::uint32_t>& bits) {
  const ParameterShape shape = shape_of(param);
  const std::size_t per = shape.count ? param.regs.size() / shape.count : param.regs.size();
  auto element = [&](std::size_t e) {
    std::string args;
    for (std::size_t c = 0; c < per; ++c) {
      if (c) args += ", ";
      const std::size_t i = e * per + c;
      args += detail::constant_text(program.regs[param.regs[i]].type, bits[i]);
    }
    return per == 1 ? args : shape.element + "(" + args + ")";
  };
  if (!shape.count) return element(0);
  std::string list;
  for (std::size_t e = 0; e < shape.count; ++e) list += (e ? ", " : "") + element(e);
  return param.type + "(" + list + ")";
}

struct InterfaceUse {
  std::vector<std::string> varyings;
  bool time = false, tile = false;
};

InterfaceUse interface_use(const ir::Program& program) {
  InterfaceUse use;
  for (const ir::InputBinding& in : program.inputs) {
    const ir::InputInfo* info = ir::find_input(in.name);
    if (in.name == "time") use.time = true;
    else if (in.name == "tile") use.tile = true;
    else if (in.name == "gl_FragCoord") continue;  // GLSL's own (Shadertoy's fragCoord)
    else if (info && info->varying &&
             std::find(use.varyings.begin(), use.varyings.end(), in.name) == use.varyings.end())
      use.varyings.push_back(in.name);
  }
  return use;
}

std::string vector_type(int components) {
  return components == 1 ? "float" : "vec" + std::to_string(components);
}

// Declarations of the texture's inputs and parameters, for the target.
std::string interface_text(const ir::Program& program, const InterfaceUse& use,
                           const EmitOptions& options) {
  std::string text;
  const bool shadertoy = options.target == Target::Shadertoy;
  if (!shadertoy) {
    for (const std::string& name : use.varyings)
      text += "in " + vector_type(ir::find_input(name)->components) + " " + name + ";\n";
    if (use.time) text += "uniform float time;\n";
    if (use.tile) text += "uniform vec2 tile;\n";
  }
  for (std::size_t p = 0; p < program.params.size(); ++p) {
    const ir::Parameter& param = program.params[p];
    (void)parameter_component(param, 0);  // refuses types a uniform cannot have
    const std::vector<std::uint32_t>& bits =
        p < options.parameter_values.size() ? options.parameter_values[p] : param.defaults;
    const ir::ConventionUniform* convention = ir::bound_convention(param);
    if (shadertoy && convention && convention->tool == ir::ShaderTool::Shadertoy) continue;  // Shadertoy sets it
    if (shadertoy)
      text += "const " + param.type + " " + param.name + " = " + parameter_value(program, param, bits) + ";\n";
    else if (options.target == Target::Glsl330)
      text += "uniform " + param.type + " " + param.name + " = " + parameter_value(program, param, bits) + ";\n";
    else
      text += "uniform " + param.type + " " + param.name + ";  // default " +
              parameter_value(program, param, bits) + "\n";
  }
  for (const ir::TextureSlot& slot : program.textures) {
    if (!shadertoy) {
      text += "uniform sampler2D " + slot.name + ";\n";
    } else if (!(slot.name.size() == 9 && slot.name.starts_with("iChannel") && slot.name[8] >= '0' && slot.name[8] <= '3')) {
      throw GlslError(slot.loc, "Shadertoy binds images only as iChannel0 to iChannel3: name the sampler2D '" + slot.name +
                                    "' one of them for --target shadertoy");
    }
  }
  if (!shadertoy) text += "out vec4 ptl_color;\n";
  return text;
}

// Shadertoy has no varyings: the inputs as `proctex bake` shades the unit square.
std::string shadertoy_inputs(const InterfaceUse& use) {
  std::string text = "  vec2 uv = fragCoord / iResolution.xy;\n";
  auto uses = [&](const char* name) {
    return std::find(use.varyings.begin(), use.varyings.end(), name) != use.varyings.end();
  };
  if (uses("P") || uses("Pref")) text += "  vec3 P = vec3(uv, 0.0);\n";
  if (uses("Pref")) text += "  vec3 Pref = P;\n";
  if (uses("N")) text += "  vec3 N = vec3(0.0, 0.0, 1.0);\n";
  if (uses("I")) text += "  vec3 I = vec3(0.0, 0.0, -1.0);\n";
  if (uses("C")) text += "  vec4 C = vec4(0.0);\n";
  if (uses("Cd")) text += "  vec4 Cd = vec4(1.0);\n";
  if (use.time) text += "  float time = iTime;\n";
  if (use.tile) text += "  vec2 tile = vec2(0.0);\n";
  return text;
}

std::string declarations(const ir::Program& program) {
  std::string text;
  const char* type_names[] = {"float", "int", "bool"};
  const char* zero[] = {"0.0", "0", "false"};
  for (int t = 0; t < 3; ++t) {
    std::string line;
    int on_line = 0;
    for (ir::Reg r = 0; r < program.regs.size(); ++r) {
      if (static_cast<int>(program.regs[r].type) != t) continue;
      line += (on_line ? ", " : std::string("  ") + type_names[t] + " ") + reg_name(r) + " = " + zero[t];
      if (++on_line == 8) {
        text += line + ";\n";
        line.clear();
        on_line = 0;
      }
    }
    if (on_line) text += line + ";\n";
  }
  for (std::uint32_t k = 0; k < program.loop_count; ++k)
    text += "  int ptl_ticks" + std::to_string(k) + " = 0;\n";
  if (program.loop_count) text += "  bool ptl_over_budget = false;\n";
  if (!program.noise_sites.empty()) text += "  bool ptl_bad_noise = false;\n";
  return text;
}

std::string input_copies(const ir::Program& program, Target target) {
  std::string text;
  for (const ir::InputBinding& in : program.inputs) {
    const ir::InputInfo* info = ir::find_input(in.name);
    std::string value = in.name == "gl_FragCoord" && target == Target::Shadertoy ? "fragCoord" : in.name;
    if (info && info->components > 1) value += std::string(".") + "xyzw"[in.component];
    text += "  " + reg_name(in.reg) + " = " + value + ";\n";
  }
  for (const ir::Parameter& param : program.params)
    for (std::size_t i = 0; i < param.regs.size(); ++i)
      text += "  " + reg_name(param.regs[i]) + " = " + parameter_component(param, i) + ";\n";
  return text;
}

std::string body(const ir::Program& program, const EmitOptions& options, Library& library) {
  const std::vector<detail::Step> steps = detail::structure(program);
  const detail::InstructionWriter writer(program, options.max_iterations);
  std::string text;
  int depth = 1;
  auto line = [&](const std::string& s) { text += std::string(2 * depth, ' ') + s + "\n"; };
  for (std::size_t i = 0; i < program.code.size(); ++i) {
    const ir::Instruction& in = program.code[i];
    switch (steps[i]) {
      case detail::Step::Nothing:
      case detail::Step::Dead: break;
      case detail::Step::OpenLoop: line("for (;;) {"); ++depth; break;
      case detail::Step::OpenIf: line("if (" + reg_name(in.src[0]) + ") {"); ++depth; break;
      case detail::Step::CloseLoop:
      case detail::Step::CloseIf: --depth; line("}"); break;
      case detail::Step::BreakUnless: line("if (!" + reg_name(in.src[0]) + ") break;"); break;
      case detail::Step::BreakIf: line("if (" + reg_name(in.src[0]) + ") break;"); break;
      case detail::Step::Plain:
        for (const std::string& s : writer.statements(in, library)) line(s);
        break;
    }
  }
  return text;
}

std::string component_or(const ir::Output* output, std::size_t i, const char* otherwise) {
  return output && i < output->regs.size() ? reg_name(output->regs[i]) : otherwise;
}

// RGBA as the VM's OutputBatch defines it: a vec3 colour gets alpha 1, alpha is multiplied by
// the opacity, discarded pixels are (0, 0, 0, 0).
std::string result(const ir::Program& program, const char* target) {
  const ir::Output* color = nullptr;
  const ir::Output* opacity = nullptr;
  for (const ir::Output& out : program.outputs) {
    if (out.role == ir::OutputRole::Color) color = &out;
    if (out.role == ir::OutputRole::Opacity) opacity = &out;
  }
  std::string text = "  vec4 ptl_result = vec4(" + component_or(color, 0, "0.0") + ", " +
                     component_or(color, 1, "0.0") + ", " + component_or(color, 2, "0.0") + ", " +
                     component_or(color, 3, "1.0") + ");\n";
  if (opacity) text += "  ptl_result.a *= " + reg_name(opacity->regs[0]) + ";\n";
  if (program.discard) text += "  if (" + reg_name(*program.discard) + ") ptl_result = vec4(0.0);\n";
  if (program.loop_count)
    text += "  if (ptl_over_budget) ptl_result = vec4(" + float_literal(kBudgetColour[0]) + ", " +
            float_literal(kBudgetColour[1]) + ", " + float_literal(kBudgetColour[2]) + ", " +
            float_literal(kBudgetColour[3]) + ");  // a loop passed its budget\n";
  if (!program.noise_sites.empty())
    text += "  if (ptl_bad_noise) ptl_result = vec4(" + float_literal(kBudgetColour[0]) + ", " +
            float_literal(kBudgetColour[1]) + ", " + float_literal(kBudgetColour[2]) + ", " +
            float_literal(kBudgetColour[3]) + ");  // a noise got values the CPU refuses\n";
  return text + "  " + target + " = ptl_result;\n";
}

}  // namespace

Shader emit(const ir::Program& program, const EmitOptions& options) {
  refuse_fields(program);
  const InterfaceUse use = interface_use(program);
  Library library;
  const std::string main_body = body(program, options, library);

  Shader shader;
  shader.varyings = use.varyings;
  shader.reads_time = use.time;
  for (const ir::TextureSlot& slot : program.textures) shader.textures.push_back(slot.name);
  shader.reads_tile = use.tile;
  std::string& s = shader.source;
  // #version must come first, before any comment.
  if (options.target == Target::WebGL2) s += "#version 300 es\n";
  if (options.target == Target::Glsl330) s += "#version 330 core\n";
  s += "// " + (program.source_name.empty() ? std::string("texture") : program.source_name) +
       ", by proctex glsl --target " + std::string(target_name(options.target)) +
       ": one line per scalar IR instruction (docs/glsl.md)\n";
  if (options.target == Target::WebGL2) s += "precision highp float;\nprecision highp int;\n";
  s += interface_text(program, use, options);
  s += library.text();
  if (options.target == Target::Shadertoy) {
    s += "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n" + shadertoy_inputs(use);
  } else {
    s += "void main() {\n";
  }
  s += declarations(program) + input_copies(program, options.target) + main_body;
  s += result(program, options.target == Target::Shadertoy ? "fragColor" : "ptl_color");
  s += "}\n";
  return shader;
}

}  // namespace proctex::glsl
