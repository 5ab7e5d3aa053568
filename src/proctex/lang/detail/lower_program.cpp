// The program around main: inputs, surface fields, parameters, globals, outputs, the discard
// register.
#include <map>

#include "proctex/lang/detail/lowering.h"

namespace proctex::lang::detail {

std::string component_name(const std::string& base, const Type& type, std::size_t i) {
  if (type.components() == 1) return base;
  if (type.is_vector()) return base + "." + "xyzw"[i];
  return base + "." + std::to_string(i);
}

ir::Program lower_program(const CheckedProgram& checked, std::string_view source_name,
                          const ir::ConstantEvaluator& evaluate) {
  ir::Program program;
  program.source_name = std::string(source_name);
  Lowerer lower(program, evaluate);
  std::map<std::pair<std::string, int>, Reg> input_regs;
  auto input_reg = [&](const std::string& name, int component) {
    auto key = std::make_pair(name, component);
    if (auto it = input_regs.find(key); it != input_regs.end()) return it->second;
    const Reg r = lower.fresh(ir::Type::Float, name + (name == "time" ? "" : std::string(".") + "xyzw"[component]));
    program.inputs.push_back(ir::InputBinding{name, component, r});
    input_regs[key] = r;
    return r;
  };

  if (checked.main && checked.main->may_discard) {
    const Reg d = lower.fresh(ir::Type::Bool, "discard");
    lower.emit(ir::Op::Const, {d}, {}, 0);
    lower.discard_ = d;
    program.discard = d;
  }
  if (checked.frag_color->used || checked.frag_color->written) {
    VarState state;
    state.regs = lower.zeros(checked.frag_color->type).regs;
    state.name = "gl_FragColor";
    state.type = checked.frag_color->type;
    lower.vars_[checked.frag_color] = state;
  }
  if (checked.frag_coord->used) {
    // x and y are inputs; z = 0 and w = 1, as for a fragment with no depth.
    VarState state;
    state.name = "gl_FragCoord";
    state.type = checked.frag_coord->type;
    state.regs = {input_reg("gl_FragCoord", 0), input_reg("gl_FragCoord", 1)};
    for (const float constant : {0.0f, 1.0f}) {
      const Reg r = lower.fresh(ir::Type::Float, std::string("gl_FragCoord.") + (constant == 0.0f ? "z" : "w"));
      lower.emit(ir::Op::Const, {r}, {}, ir::float_bits(constant));
      state.regs.push_back(r);
    }
    lower.vars_[checked.frag_coord] = state;
  }
  for (std::size_t g = 0; g < checked.globals.size(); ++g) {
    const VarSymbol& symbol = *checked.globals[g];
    if (symbol.type.is_error()) continue;
    VarState state;
    state.name = symbol.name;
    state.type = symbol.type;
    switch (symbol.storage) {
      case Storage::Input: {
        if (symbol.field) {
          // A vector field is one binding per component, "color.x" ... (ir::FieldBinding).
          const int n = symbol.type.components();
          for (int c = 0; c < n; ++c) {
            const std::string name = n == 1 ? symbol.name : symbol.name + "." + "xyzw"[c];
            const Reg r = lower.fresh(ir::Type::Float, name);
            program.fields.push_back(ir::FieldBinding{name, r});
            state.regs.push_back(r);
          }
          lower.vars_[&symbol] = state;
          break;
        }
        const bool mc = symbol.name == "MCposition";
        const std::string bound = mc ? "P" : symbol.name;
        for (int c = 0; c < symbol.type.components(); ++c) state.regs.push_back(input_reg(bound, c));
        lower.vars_[&symbol] = state;
        break;
      }
      case Storage::Uniform: {
        if (symbol.type.base == Base::Sampler2D) {
          lower.texture_slots_[&symbol] = static_cast<std::uint32_t>(program.textures.size());
          program.textures.push_back(ir::TextureSlot{symbol.name, symbol.loc});
          break;
        }
        std::vector<ir::Type> types;
        component_types(symbol.type, types);
        ir::Parameter param;
        param.name = symbol.name;
        param.type = symbol.type.name();
        param.loc = symbol.loc;
        for (std::size_t i = 0; i < types.size(); ++i) {
          const Reg r = lower.fresh(types[i], component_name(symbol.name, symbol.type, i));
          param.regs.push_back(r);
          param.defaults.push_back(symbol.const_value && i < symbol.const_value->size()
                                       ? (*symbol.const_value)[i]
                                       : 0u);
        }
        param.declared_value = symbol.const_value.has_value();
        state.regs = param.regs;
        program.params.push_back(std::move(param));
        lower.vars_[&symbol] = state;
        break;
      }
      case Storage::Const: break;  // read from its folded value
      default: {
        const Declarator* d = symbol.declarator;
        lower.declare(symbol, d ? d->init.get() : nullptr);
        break;
      }
    }
  }
  if (checked.main && checked.main->definition) {
    lower.push_context(MaskContext::Kind::Function, std::nullopt, false);
    lower.statement(*checked.main->definition->body);
    lower.pop_context();
  }
  // Outputs: fresh registers holding each output's final value.
  auto add_output = [&](const VarSymbol& symbol) {
    ir::Output output;
    output.name = symbol.name;
    output.role = symbol.role;
    auto it = lower.vars_.find(&symbol);
    const std::vector<Reg> regs = it != lower.vars_.end() ? it->second.regs : lower.zeros(symbol.type).regs;
    for (std::size_t i = 0; i < regs.size(); ++i) {
      const Reg r = lower.fresh(lower.reg_type(regs[i]), component_name(symbol.name, symbol.type, i));
      lower.emit(ir::Op::Mov, {r}, {regs[i]});
      output.regs.push_back(r);
    }
    program.outputs.push_back(std::move(output));
  };
  if (checked.frag_color->used || checked.frag_color->written) add_output(*checked.frag_color);
  for (const VarSymbol* g : checked.globals)
    if (g->storage == Storage::Output && !g->type.is_error()) add_output(*g);
  lower.finish();
  return program;
}

}  // namespace proctex::lang::detail
