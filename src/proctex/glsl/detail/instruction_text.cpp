#include "proctex/glsl/detail/instruction_text.h"

#include <string_view>

#include "proctex/glsl/detail/glsl_text.h"
#include "proctex/glsl/detail/vm_helpers.h"
#include "proctex/glsl/emitter.h"
#include "proctex/glsl/noise_glsl.h"

namespace proctex::glsl::detail {

namespace {

std::string r(ir::Reg reg) { return reg_name(reg); }

std::string vec_type(int n, bool integer) {
  if (n == 1) return integer ? "int" : "float";
  return std::string(integer ? "ivec" : "vec") + std::to_string(n);
}

// GLSL's spelling of the ops that are an operator or a built-in function with the VM's meaning.
struct Spelling {
  ir::Op op;
  std::string_view text;  // an infix operator, or a function name
  bool infix;
};

constexpr Spelling kSpellings[] = {
    {ir::Op::FAdd, "+", true},   {ir::Op::FSub, "-", true},   {ir::Op::FMul, "*", true},
    {ir::Op::FDiv, "/", true},   {ir::Op::IAdd, "+", true},   {ir::Op::ISub, "-", true},
    {ir::Op::IMul, "*", true},   {ir::Op::IAnd, "&", true},   {ir::Op::IOr, "|", true},
    {ir::Op::IXor, "^", true},   {ir::Op::FEq, "==", true},   {ir::Op::FNe, "!=", true},
    {ir::Op::FLt, "<", true},    {ir::Op::FLe, "<=", true},   {ir::Op::FGt, ">", true},
    {ir::Op::FGe, ">=", true},   {ir::Op::IEq, "==", true},   {ir::Op::INe, "!=", true},
    {ir::Op::ILt, "<", true},    {ir::Op::ILe, "<=", true},   {ir::Op::IGt, ">", true},
    {ir::Op::IGe, ">=", true},   {ir::Op::BAnd, "&&", true},  {ir::Op::BOr, "||", true},
    {ir::Op::BXor, "!=", true},  {ir::Op::BEq, "==", true},
    {ir::Op::FMod, "mod", false},  // x - y floor(x / y), as the VM
    {ir::Op::FMin, "min", false},  {ir::Op::FMax, "max", false},   {ir::Op::FAbs, "abs", false},
    {ir::Op::FSign, "sign", false}, {ir::Op::Floor, "floor", false}, {ir::Op::Ceil, "ceil", false},
    {ir::Op::Fract, "fract", false}, {ir::Op::Trunc, "trunc", false},
    {ir::Op::RoundEven, "roundEven", false}, {ir::Op::Sqrt, "sqrt", false},
    {ir::Op::InvSqrt, "inversesqrt", false}, {ir::Op::Exp, "exp", false},
    {ir::Op::Exp2, "exp2", false}, {ir::Op::Log, "log", false},   {ir::Op::Log2, "log2", false},
    {ir::Op::Sin, "sin", false},   {ir::Op::Cos, "cos", false},   {ir::Op::Tan, "tan", false},
    {ir::Op::Asin, "asin", false}, {ir::Op::Acos, "acos", false}, {ir::Op::Atan, "atan", false},
    {ir::Op::Atan2, "atan", false}, {ir::Op::Sinh, "sinh", false}, {ir::Op::Cosh, "cosh", false},
    {ir::Op::Tanh, "tanh", false}, {ir::Op::Asinh, "asinh", false},
    {ir::Op::Acosh, "acosh", false}, {ir::Op::Atanh, "atanh", false},
    {ir::Op::Mix, "mix", false},  // x (1 - a) + y a, as the VM
    {ir::Op::IsNan, "isnan", false}, {ir::Op::IsInf, "isinf", false},
    {ir::Op::IMin, "min", false},  {ir::Op::IMax, "max", false},  {ir::Op::ISign, "sign", false},
    {ir::Op::FBits, "floatBitsToInt", false}, {ir::Op::BitsF, "intBitsToFloat", false},
    {ir::Op::IToF, "float", false}, {ir::Op::BToF, "float", false}, {ir::Op::BToI, "int", false},
    {ir::Op::DFdx, "dFdx", false}, {ir::Op::DFdy, "dFdy", false},
};

const Spelling* spelling(ir::Op op) {
  for (const Spelling& s : kSpellings)
    if (s.op == op) return &s;
  return nullptr;
}

std::string call(std::string_view function, const std::vector<ir::Reg>& src) {
  std::string text = std::string(function) + "(";
  for (std::size_t i = 0; i < src.size(); ++i) text += (i ? ", " : "") + r(src[i]);
  return text + ")";
}

}  // namespace

InstructionWriter::InstructionWriter(const ir::Program& program, std::uint64_t max_iterations)
    : program_(program), max_iterations_(max_iterations), constant_(program.regs.size()) {
  std::vector<int> writes(program.regs.size(), 0);
  for (const ir::Instruction& in : program.code)
    for (ir::Reg d : in.dst) ++writes[d];
  for (const ir::Instruction& in : program.code)
    if (in.op == ir::Op::Const && writes[in.dst[0]] == 1) constant_[in.dst[0]] = in.imm;
}

std::string InstructionWriter::expression(const ir::Instruction& in, Library& library) const {
  const auto& s = in.src;
  switch (in.op) {
    case ir::Op::Mov: return r(s[0]);
    case ir::Op::Sel: return r(s[0]) + " ? " + r(s[1]) + " : " + r(s[2]);
    case ir::Op::Const: return constant_text(program_.regs[in.dst[0]].type, in.imm);
    case ir::Op::FNeg:
    case ir::Op::INeg: return "-" + r(s[0]);
    case ir::Op::INot: return "~" + r(s[0]);
    case ir::Op::BNot: return "!" + r(s[0]);
    case ir::Op::BAndNot: return r(s[0]) + " && !" + r(s[1]);
    case ir::Op::IShl: return r(s[0]) + " << (" + r(s[1]) + " & 31)";
    case ir::Op::IShr: return r(s[0]) + " >> (" + r(s[1]) + " & 31)";  // sign-extending in GLSL
    case ir::Op::FToB: return r(s[0]) + " != 0.0";
    case ir::Op::IToB: return r(s[0]) + " != 0";
    default: break;
  }
  const std::string helper = vm_helper(in.op, library);
  if (!helper.empty()) return call(helper, s);
  const Spelling* sp = spelling(in.op);
  if (!sp)
    throw GlslError(in.loc, "internal error: no GLSL for the IR op '" +
                                std::string(ir::op_info(in.op).name) + "'");
  if (sp->infix) return r(s[0]) + " " + std::string(sp->text) + " " + r(s[1]);
  return call(sp->text, s);
}

std::vector<std::string> InstructionWriter::statements(const ir::Instruction& in, Library& library) const {
  switch (in.op) {
    case ir::Op::Noise: return noise(in, library);
    case ir::Op::Spline: return spline(in, library);
    case ir::Op::Texture: return texture(in);
    case ir::Op::LoopBegin: return {"ptl_ticks" + std::to_string(in.imm) + " = 0;"};
    case ir::Op::LoopTick: {
      // The VM fails once the counter passes the budget; a shader cannot fail, so the pixel
      // shows the budget colour and every enclosing loop stops at its next tick.
      const std::string k = std::to_string(in.imm);
      return {"if (ptl_over_budget || ++ptl_ticks" + k + " > " + std::to_string(max_iterations_) +
              ") { ptl_over_budget = true; break; }"};
    }
    default: return {r(in.dst[0]) + " = " + expression(in, library) + ";"};
  }
}

// The checks noise.cpp's validate() makes of a noise's configuration, for the values that arrive
// at run time (uniforms a user drags): where the CPU refuses the noise with an error, the pixel
// shows the error colour instead of some value.
void add_noise_config_check(Library& library) {
  library.add("ptl_check_noise_config",
              "bool ptl_check_noise_config(float octaves, float lacunarity, float gain, float offset,\n"
              "    float ridge_gain, float gradient_weight, float jitter, float warp_amplitude,\n"
              "    float warp_frequency, bool fractal, ivec4 period) {\n"
              "  bool periodic = any(notEqual(period, ivec4(0)));\n"
              "  if (any(lessThan(period, ivec4(0))) || any(greaterThan(period, ivec4(1048576)))) return false;\n"
              "  if (!(jitter >= 0.0 && jitter <= 1.0) || !(gradient_weight >= 0.0 && gradient_weight <= 1.0)) return false;\n"
              "  if (fractal) {\n"
              "    if (!(octaves > 0.0 && octaves <= 32.0) || !(lacunarity > 0.0) || isinf(lacunarity)) return false;\n"
              "    if (isnan(gain) || isinf(gain) || isnan(offset) || isinf(offset) || isnan(ridge_gain) || isinf(ridge_gain)) return false;\n"
              "    if (periodic && floor(lacunarity) != lacunarity) return false;\n"
              "    // The last octave's frequency and amplitude below 1e30 (log(1e30) = 69.08).\n"
              "    float last = ceil(octaves) - 1.0;\n"
              "    if (last * log(lacunarity) >= 69.0775 || last * log(abs(gain)) >= 69.0775) return false;\n"
              "    vec4 top = vec4(period) * exp(last * log(lacunarity));\n"
              "    if (any(greaterThan(top, vec4(1048576.0)))) return false;\n"
              "  }\n"
              "  if (warp_amplitude != 0.0) {\n"
              "    if (isnan(warp_amplitude) || isinf(warp_amplitude) || isnan(warp_frequency) || isinf(warp_frequency)) return false;\n"
              "    vec4 warped = vec4(period) * warp_frequency;\n"
              "    if (periodic && any(notEqual(warped, floor(warped)))) return false;\n"
              "  }\n"
              "  return true;\n"
              "}\n");
}

std::vector<std::string> InstructionWriter::noise(const ir::Instruction& in, Library& library) const {
  const ir::NoiseSite& site = program_.noise_sites.at(in.imm);
  const int d = site.dims;
  const ir::Reg seed_reg = in.src[d + static_cast<int>(ir::NoiseConfig::Seed)];
  if (!constant_[seed_reg])
    throw GlslError(in.loc, "a noise seed that is not a constant cannot run on the GPU (the shader "
                            "holds each seed's permutation as a table): write the seed as a number");
  std::string function;
  try {
    function = add_noise_function(site, *constant_[seed_reg], library);
  } catch (const GlslError&) {
    throw;
  } catch (const UserError& e) {
    throw GlslError(in.loc, e.what());
  }
  auto vec_of = [&](int first, bool integer) {
    std::string text = vec_type(d, integer) + "(";
    for (int a = 0; a < d; ++a) text += (a ? ", " : "") + r(in.src[first + a]);
    return text + ")";
  };
  std::string args = vec_of(0, false);
  for (int c = 1; c < ir::kNoiseConfigCount; ++c) args += ", " + r(in.src[d + c]);
  args += ", " + (site.periodic ? vec_of(d + ir::kNoiseConfigCount, true) : vec_type(d, true) + "(0)");
  add_noise_config_check(library);
  std::string config;
  for (int c = 1; c < ir::kNoiseConfigCount; ++c) config += r(in.src[d + c]) + ", ";
  std::string period4 = "ivec4(";
  for (int a = 0; a < 4; ++a)
    period4 += (a ? ", " : "") + (site.periodic && a < d ? r(in.src[d + ir::kNoiseConfigCount + a]) : std::string("0"));
  period4 += ")";
  std::vector<std::string> out;
  out.push_back("{");
  out.push_back("  if (!ptl_check_noise_config(" + config + (site.fractal != ir::NoiseFractal::None ? "true" : "false") +
                ", " + period4 + ")) ptl_bad_noise = true;");
  out.push_back("  " + vec_type(d, false) + " g;");
  out.push_back("  " + r(in.dst[0]) + " = " + function + "(" + args + ", g);");
  if (site.gradient)
    for (int a = 0; a < d; ++a)
      out.push_back("  " + r(in.dst[1 + a]) + " = g" + (d == 1 ? "" : std::string(".") + "xyzw"[a]) + ";");
  out.push_back("}");
  return out;
}

// GLSL ES 3.00's own functions, with the same operands (ir/program.h TextureMode); the GPU's
// implicit level of detail comes from its derivatives of the coordinates, as the VM's from the
// quad's. Locals are ptl_ names, which no texture's own names can be.
std::vector<std::string> InstructionWriter::texture(const ir::Instruction& in) const {
  const std::string sampler = program_.textures.at(ir::texture_slot(in.imm)).name;
  auto s = [&](std::size_t i) { return r(in.src[i]); };
  const std::string uv = "vec2(" + s(0) + ", " + s(1) + ")";
  std::string call;
  switch (ir::texture_mode(in.imm)) {
    case ir::TextureMode::Implicit: call = "texture(" + sampler + ", " + uv + ")"; break;
    case ir::TextureMode::Bias: call = "texture(" + sampler + ", " + uv + ", " + s(2) + ")"; break;
    case ir::TextureMode::Lod: call = "textureLod(" + sampler + ", " + uv + ", " + s(2) + ")"; break;
    case ir::TextureMode::Grad:
      call = "textureGrad(" + sampler + ", " + uv + ", vec2(" + s(2) + ", " + s(3) + "), vec2(" + s(4) + ", " + s(5) + "))";
      break;
    case ir::TextureMode::Fetch: {
      // GL leaves a fetch outside the image or its levels undefined; the VM reads 0 there, and
      // so does this (a ternary evaluates only the side it picks).
      const std::string p = "ivec2(" + s(0) + ", " + s(1) + ")", level = s(2);
      return {"{",
              "  ivec2 ptl_base = textureSize(" + sampler + ", 0);",
              "  bool ptl_inside = " + level + " >= 0 && " + level + " <= int(floor(log2(float(max(ptl_base.x, ptl_base.y))))) && all(greaterThanEqual(" +
                  p + ", ivec2(0))) && all(lessThan(" + p + ", textureSize(" + sampler + ", clamp(" + level + ", 0, 15))));",
              "  vec4 ptl_texel = ptl_inside ? texelFetch(" + sampler + ", " + p + ", " + level + ") : vec4(0.0);",
              "  " + r(in.dst[0]) + " = ptl_texel.x;", "  " + r(in.dst[1]) + " = ptl_texel.y;",
              "  " + r(in.dst[2]) + " = ptl_texel.z;", "  " + r(in.dst[3]) + " = ptl_texel.w;", "}"};
    }
    case ir::TextureMode::Size:
      return {"{", "  ivec2 ptl_size = textureSize(" + sampler + ", " + s(0) + ");", "  " + r(in.dst[0]) + " = ptl_size.x;",
              "  " + r(in.dst[1]) + " = ptl_size.y;", "}"};
  }
  std::vector<std::string> out = {"{", "  vec4 ptl_texel = " + call + ";"};
  for (std::size_t k = 0; k < 4; ++k) out.push_back("  " + r(in.dst[k]) + " = ptl_texel." + "xyzw"[k] + ";");
  out.push_back("}");
  return out;
}

std::vector<std::string> InstructionWriter::spline(const ir::Instruction& in, Library& library) const {
  add_spline_helpers(library);
  const std::size_t k = in.imm;
  const std::size_t knots = (in.src.size() - 1) / k;
  const std::string n = std::to_string(knots);
  std::vector<std::string> out;
  out.push_back("{");
  out.push_back("  float t;");
  out.push_back("  int s = ptl_spline_span(" + r(in.src[0]) + ", " + n + ", t);");
  for (std::size_t c = 0; c < k; ++c) {
    std::string knot_list;
    for (std::size_t j = 0; j < knots; ++j) knot_list += (j ? ", " : "") + r(in.src[1 + j * k + c]);
    const std::string array = "k" + std::to_string(c);
    out.push_back("  float " + array + "[" + n + "] = float[" + n + "](" + knot_list + ");");
    out.push_back("  " + r(in.dst[c]) + " = ptl_catmull_rom(t, " + array + "[s], " + array + "[s + 1], " +
                  array + "[s + 2], " + array + "[s + 3]);");
  }
  out.push_back("}");
  return out;
}

}  // namespace proctex::glsl::detail
