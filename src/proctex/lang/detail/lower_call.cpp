// Lowering of calls: constructors, inlined user functions, built-ins (scalarised), noise and
// splines.
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <numbers>

#include "proctex/lang/detail/builtins.h"
#include "proctex/lang/detail/lowering.h"

namespace proctex::lang::detail {

using ir::Op;

namespace {

constexpr ir::Type kF = ir::Type::Float;

// Column-major square matrix helpers for determinant and inverse.
std::vector<Reg> minor_of(const std::vector<Reg>& m, int n, int skip_col, int skip_row) {
  std::vector<Reg> out;
  for (int c = 0; c < n; ++c) {
    if (c == skip_col) continue;
    for (int r = 0; r < n; ++r)
      if (r != skip_row) out.push_back(m[static_cast<std::size_t>(c * n + r)]);
  }
  return out;
}

}  // namespace

Value Lowerer::call(const Expr& e) {
  switch (e.call) {
    case CallKind::Constructor: return constructor(e);
    case CallKind::User: return inline_call(e);
    case CallKind::Builtin: return builtin(e);
    case CallKind::Spline: return spline(e);
    case CallKind::Unresolved: break;
  }
  return zeros(e.type);
}

Value Lowerer::inline_call(const Expr& e) {
  const FunctionInfo* f = e.callee;
  const FunctionDecl* def = f->definition;
  if (!def || !def->body) return zeros(e.type);
  std::vector<Value> values;
  std::vector<LValue> places(e.args.size());
  for (std::size_t i = 0; i < e.args.size(); ++i) {
    const ParamDir dir = f->dirs[i];
    if (dir == ParamDir::In) {
      Value v = expr(*e.args[i]);
      // The callee may write the global an argument was read from; parameters are copies.
      if (!f->writes_globals.empty())
        for (Reg& r : v.regs) r = op(Op::Mov, reg_type(r), {r}, e.loc);
      values.push_back(std::move(v));
    } else {
      places[i] = lvalue(*e.args[i]);
      values.push_back(dir == ParamDir::InOut ? read(places[i]) : zeros(f->params[i]));
    }
  }
  if (f->may_discard)
    for (MaskContext& c : ctx_) own_mask(c);
  push_context(MaskContext::Kind::Function, mask(), false, f);
  VarState result;
  result.regs = zeros(f->ret).regs;
  result.region = region_ - 1;
  result.name = f->name + ".return";
  result.type = f->ret;
  vars_[f] = std::move(result);
  for (std::size_t i = 0; i < def->params.size(); ++i) {
    const VarSymbol* symbol = def->params[i].symbol;
    if (!symbol) continue;
    VarState state;
    state.regs = values[i].regs;
    // out and inout parameters outlive an early return (they are copied back): they belong to
    // the caller's region.
    state.region = f->dirs[i] == ParamDir::In ? region_ : region_ - 1;
    state.name = symbol->name;
    state.type = symbol->type;
    vars_[symbol] = std::move(state);
  }
  statement(*def->body);
  pop_context();
  Value out{e.type, vars_[f].regs};
  vars_.erase(f);
  for (std::size_t i = 0; i < def->params.size(); ++i) {
    const VarSymbol* symbol = def->params[i].symbol;
    if (f->dirs[i] != ParamDir::In && symbol)
      write(places[i], Value{f->params[i], vars_[symbol].regs}, e.loc);
    if (symbol) vars_.erase(symbol);
  }
  return out;
}

Value Lowerer::spline(const Expr& e) {
  std::vector<Reg> src;
  for (const auto& a : e.args) {
    const Value v = expr(*a);
    src.insert(src.end(), v.regs.begin(), v.regs.end());
  }
  const int k = e.type.components();
  Value out{e.type, {}};
  for (int i = 0; i < k; ++i) out.regs.push_back(fresh(kF));
  emit(Op::Spline, out.regs, std::move(src), static_cast<std::uint32_t>(k), e.loc);
  return out;
}

Value Lowerer::texture(const Expr& e) {
  const BuiltinRow& row = *e.builtin;
  // The checker typed the first argument sampler2D, which only a sampler uniform's name is.
  const auto slot = texture_slots_.find(e.args[0]->var);
  if (e.args[0]->kind != ExprKind::Ident || slot == texture_slots_.end())
    throw std::logic_error("texture lookup without a sampler uniform");
  std::vector<Reg> src;
  for (std::size_t i = 1; i < e.args.size(); ++i) {
    const Value v = expr(*e.args[i]);
    src.insert(src.end(), v.regs.begin(), v.regs.end());
  }
  Value out{e.type, {}};
  const ir::Type component = row.texture_mode == ir::TextureMode::Size ? ir::Type::Int : kF;
  for (std::size_t k = 0; k < ir::texture_destination_count(row.texture_mode); ++k) out.regs.push_back(fresh(component));
  emit(Op::Texture, out.regs, std::move(src), ir::texture_imm(slot->second, row.texture_mode), e.loc);
  return out;
}

Value Lowerer::builtin(const Expr& e) {
  const BuiltinRow& row = *e.builtin;
  if (row.lower == Lower::Texture) return texture(e);
  const BuiltinShape shape{e.builtin_n, e.builtin_cols, e.builtin_rows};
  const SourceLoc loc = e.loc;
  std::vector<Value> args;
  std::vector<LValue> outs;
  for (std::size_t i = 0; i < e.args.size(); ++i) {
    bool is_out = false;
    builtin_type(row, static_cast<int>(i), shape, &is_out);
    if (is_out) {
      outs.push_back(lvalue(*e.args[i]));
      args.push_back(Value{e.args[i]->type, {}});
    } else {
      args.push_back(expr(*e.args[i]));
    }
  }
  const Type result = e.type;
  Value out{result, {}};
  auto at = [&](std::size_t arg, std::size_t i) {
    const auto& regs = args[arg].regs;
    return regs.size() == 1 ? regs[0] : regs[i];
  };
  auto f1 = [&](Op o, Reg a) { return op(o, kF, {a}, loc); };
  auto f2 = [&](Op o, Reg a, Reg b) { return op(o, kF, {a, b}, loc); };
  auto dot = [&](const std::vector<Reg>& a, const std::vector<Reg>& b) {
    Reg acc = f2(Op::FMul, a[0], b[0]);
    for (std::size_t i = 1; i < a.size(); ++i) acc = f2(Op::FAdd, acc, f2(Op::FMul, a[i], b[i]));
    return acc;
  };
  std::function<Reg(const std::vector<Reg>&, int)> det = [&](const std::vector<Reg>& m, int n) {
    if (n == 1) return m[0];
    if (n == 2) return f2(Op::FSub, f2(Op::FMul, m[0], m[3]), f2(Op::FMul, m[2], m[1]));
    Reg acc = 0;
    for (int c = 0; c < n; ++c) {
      const Reg term = f2(Op::FMul, m[static_cast<std::size_t>(c * n)], det(minor_of(m, n, c, 0), n - 1));
      acc = c == 0 ? term : f2(c % 2 ? Op::FSub : Op::FAdd, acc, term);
    }
    return acc;
  };
  const std::size_t n = static_cast<std::size_t>(result.components());
  switch (row.lower) {
    case Lower::Map: {
      const ir::Type t = ir_type(result.base);
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<Reg> src;
        for (std::size_t a = 0; a < args.size(); ++a) src.push_back(at(a, i));
        out.regs.push_back(op(row.op, t, std::move(src), loc));
      }
      return out;
    }
    case Lower::Radians:
    case Lower::Degrees: {
      const float k = row.lower == Lower::Radians ? std::numbers::pi_v<float> / 180.0f
                                                  : 180.0f / std::numbers::pi_v<float>;
      for (std::size_t i = 0; i < n; ++i) out.regs.push_back(f2(Op::FMul, at(0, i), float_constant(k)));
      return out;
    }
    case Lower::Modf: {
      Value whole{result, {}};
      for (std::size_t i = 0; i < n; ++i) {
        const Reg w = f1(Op::Trunc, at(0, i));
        whole.regs.push_back(w);
        out.regs.push_back(f2(Op::FSub, at(0, i), w));
      }
      write(outs[0], whole, loc);
      return out;
    }
    case Lower::Length:
      if (args[0].regs.size() == 1) return Value{result, {f1(Op::FAbs, args[0].regs[0])}};
      return Value{result, {f1(Op::Sqrt, dot(args[0].regs, args[0].regs))}};
    case Lower::Distance: {
      std::vector<Reg> d;
      for (std::size_t i = 0; i < args[0].regs.size(); ++i) d.push_back(f2(Op::FSub, at(0, i), at(1, i)));
      if (d.size() == 1) return Value{result, {f1(Op::FAbs, d[0])}};
      return Value{result, {f1(Op::Sqrt, dot(d, d))}};
    }
    case Lower::Dot: return Value{result, {dot(args[0].regs, args[1].regs)}};
    case Lower::Cross: {
      const auto& a = args[0].regs;
      const auto& b = args[1].regs;
      for (int i = 0; i < 3; ++i) {
        const std::size_t j = static_cast<std::size_t>((i + 1) % 3), k = static_cast<std::size_t>((i + 2) % 3);
        out.regs.push_back(f2(Op::FSub, f2(Op::FMul, a[j], b[k]), f2(Op::FMul, a[k], b[j])));
      }
      return out;
    }
    case Lower::Normalize: {
      const Reg s = f1(Op::InvSqrt, dot(args[0].regs, args[0].regs));
      for (std::size_t i = 0; i < n; ++i) out.regs.push_back(f2(Op::FMul, at(0, i), s));
      return out;
    }
    case Lower::FaceForward: {
      const Reg d = dot(args[2].regs, args[1].regs);
      const Reg keep = op(Op::FLt, ir::Type::Bool, {d, float_constant(0.0f)}, loc);
      for (std::size_t i = 0; i < n; ++i)
        out.regs.push_back(op(Op::Sel, kF, {keep, at(0, i), f1(Op::FNeg, at(0, i))}, loc));
      return out;
    }
    case Lower::Reflect: {
      const Reg d = dot(args[1].regs, args[0].regs);
      const Reg k = f2(Op::FMul, float_constant(2.0f), d);
      for (std::size_t i = 0; i < n; ++i)
        out.regs.push_back(f2(Op::FSub, at(0, i), f2(Op::FMul, k, at(1, i))));
      return out;
    }
    case Lower::Refract: {
      const Reg eta = args[2].regs[0];
      const Reg d = dot(args[1].regs, args[0].regs);
      const Reg one = float_constant(1.0f);
      const Reg k = f2(Op::FSub, one, f2(Op::FMul, f2(Op::FMul, eta, eta), f2(Op::FSub, one, f2(Op::FMul, d, d))));
      const Reg total = op(Op::FLt, ir::Type::Bool, {k, float_constant(0.0f)}, loc);
      const Reg s = f2(Op::FAdd, f2(Op::FMul, eta, d), f1(Op::Sqrt, k));
      for (std::size_t i = 0; i < n; ++i) {
        const Reg r = f2(Op::FSub, f2(Op::FMul, eta, at(0, i)), f2(Op::FMul, s, at(1, i)));
        out.regs.push_back(op(Op::Sel, kF, {total, float_constant(0.0f), r}, loc));
      }
      return out;
    }
    case Lower::OuterProduct:
      for (int c = 0; c < shape.cols; ++c)
        for (int r = 0; r < shape.rows; ++r)
          out.regs.push_back(f2(Op::FMul, args[0].regs[static_cast<std::size_t>(r)],
                                args[1].regs[static_cast<std::size_t>(c)]));
      return out;
    case Lower::Transpose: {
      const Type& m = args[0].type;
      for (int c = 0; c < m.rows; ++c)
        for (int r = 0; r < m.cols; ++r)
          out.regs.push_back(args[0].regs[static_cast<std::size_t>(r * m.rows + c)]);
      return out;
    }
    case Lower::Determinant: return Value{result, {det(args[0].regs, shape.n)}};
    case Lower::Inverse: {
      const int k = shape.n;
      const auto& m = args[0].regs;
      std::vector<Reg> cof(static_cast<std::size_t>(k * k));
      for (int c = 0; c < k; ++c)
        for (int r = 0; r < k; ++r) {
          const Reg minor = det(minor_of(m, k, c, r), k - 1);
          cof[static_cast<std::size_t>(c * k + r)] = (c + r) % 2 ? f1(Op::FNeg, minor) : minor;
        }
      Reg d = f2(Op::FMul, m[0], cof[0]);
      for (int c = 1; c < k; ++c)
        d = f2(Op::FAdd, d, f2(Op::FMul, m[static_cast<std::size_t>(c * k)], cof[static_cast<std::size_t>(c * k)]));
      const Reg inv = f2(Op::FDiv, float_constant(1.0f), d);
      for (int c = 0; c < k; ++c)
        for (int r = 0; r < k; ++r)
          out.regs.push_back(f2(Op::FMul, cof[static_cast<std::size_t>(r * k + c)], inv));
      return out;
    }
    case Lower::Any: return Value{result, {reduce(Op::BOr, args[0].regs, loc)}};
    case Lower::All: return Value{result, {reduce(Op::BAnd, args[0].regs, loc)}};
    case Lower::MixBool:
      for (std::size_t i = 0; i < n; ++i)
        out.regs.push_back(op(Op::Sel, kF, {at(2, i), at(1, i), at(0, i)}, loc));
      return out;
    case Lower::IClamp:
      for (std::size_t i = 0; i < n; ++i)
        out.regs.push_back(op(Op::IMin, ir::Type::Int,
                              {op(Op::IMax, ir::Type::Int, {at(0, i), at(1, i)}, loc), at(2, i)}, loc));
      return out;
    case Lower::Fwidth:
    case Lower::FilteredStep:
    case Lower::FilteredPulse: {
      const std::size_t x = row.lower == Lower::Fwidth ? 0 : args.size() - 1;
      for (std::size_t i = 0; i < n; ++i) {
        const Reg w = f2(Op::FAdd, f1(Op::FAbs, f1(Op::DFdx, at(x, i))), f1(Op::FAbs, f1(Op::DFdy, at(x, i))));
        if (row.lower == Lower::Fwidth) {
          out.regs.push_back(w);
          continue;
        }
        std::vector<Reg> src;
        for (std::size_t a = 0; a < args.size(); ++a) src.push_back(at(a, i));
        src.push_back(w);
        out.regs.push_back(op(row.op, kF, std::move(src), loc));
      }
      return out;
    }
    case Lower::Noise: return noise(e, args);
    case Lower::Texture: return texture(e);  // handled above; here for the switch
  }
  return zeros(result);
}

Value Lowerer::noise(const Expr& e, std::vector<Value>& args) {
  const NoiseForm& form = *e.builtin->noise;
  const SourceLoc loc = e.loc;
  const int dims = static_cast<int>(args[0].regs.size());
  std::vector<Reg> coords = args[0].regs;
  std::size_t next = 1;
  std::vector<Reg> periods;
  if (form.periodic) {
    periods = convert(args[1], Type::vector(Base::Int, dims), loc).regs;
    next = 2;
  }
  std::array<Reg, ir::kNoiseConfigCount> config{};
  const float defaults[ir::kNoiseConfigCount] = {0.0f, 6.0f, 1.92f, 0.5f, 1.0f,
                                                 2.0f, 0.5f, 1.0f,  0.0f, 1.0f};
  config[0] = int_constant(0);
  for (int i = 1; i < ir::kNoiseConfigCount; ++i)
    config[static_cast<std::size_t>(i)] = float_constant(defaults[i]);
  config[static_cast<std::size_t>(ir::NoiseConfig::Lacunarity)] = float_constant(form.default_lacunarity);
  for (int k = 0; k < form.config_count && next < args.size(); ++k, ++next)
    config[static_cast<std::size_t>(form.configs[static_cast<std::size_t>(k)])] = args[next].regs[0];

  auto site_index = [&](const ir::NoiseSite& site) {
    for (std::size_t i = 0; i < p_.noise_sites.size(); ++i)
      if (p_.noise_sites[i] == site) return static_cast<std::uint32_t>(i);
    p_.noise_sites.push_back(site);
    return static_cast<std::uint32_t>(p_.noise_sites.size() - 1);
  };
  auto instruction = [&](ir::NoiseCellReturn cell, Reg seed, bool gradient) {
    ir::NoiseSite site;
    site.basis = form.basis;
    site.fractal = form.fractal;
    site.cell = cell;
    site.dims = static_cast<std::uint8_t>(dims);
    site.gradient = gradient;
    site.periodic = form.periodic;
    std::vector<Reg> src = coords;
    for (std::size_t i = 0; i < config.size(); ++i) src.push_back(i == 0 ? seed : config[i]);
    src.insert(src.end(), periods.begin(), periods.end());
    std::vector<Reg> dst{fresh(kF)};
    if (gradient)
      for (int i = 0; i < dims; ++i) dst.push_back(fresh(kF));
    emit(Op::Noise, dst, std::move(src), site_index(site), loc);
    return dst;
  };
  Value out{e.type, {}};
  switch (form.post) {
    case NoiseForm::Post::None: {
      std::vector<Reg> dst = instruction(form.cell, config[0], form.gradient);
      if (form.gradient) out.regs.assign(dst.begin() + 1, dst.end());
      else out.regs.push_back(dst[0]);
      return out;
    }
    case NoiseForm::Post::CellHash: {
      const Reg v = instruction(form.cell, config[0], false)[0];
      const Reg half = float_constant(0.5f);
      out.regs.push_back(op(Op::FAdd, kF, {op(Op::FMul, kF, {v, half}, loc), half}, loc));
      return out;
    }
    case NoiseForm::Post::Cellular2:
      out.regs.push_back(instruction(ir::NoiseCellReturn::F1, config[0], false)[0]);
      out.regs.push_back(instruction(ir::NoiseCellReturn::F2, config[0], false)[0]);
      return out;
    case NoiseForm::Post::VecNoise:
      for (int seed = 1; seed <= 3; ++seed)
        out.regs.push_back(instruction(form.cell, int_constant(seed), false)[0]);
      return out;
  }
  return out;
}

}  // namespace proctex::lang::detail
