#include "proctex/lang/detail/builtins.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

namespace proctex::lang::detail {

namespace {

using ir::NoiseBasis;
using ir::NoiseCellReturn;
using ir::NoiseConfig;
using ir::NoiseFractal;
using ir::Op;
using Post = NoiseForm::Post;

constexpr NoiseConfig kSeed = NoiseConfig::Seed;

NoiseForm form(NoiseBasis basis, std::initializer_list<NoiseConfig> configs,
               NoiseFractal fractal = NoiseFractal::None, bool gradient = false,
               Post post = Post::None, NoiseCellReturn cell = NoiseCellReturn::F1) {
  NoiseForm f;
  f.basis = basis;
  f.fractal = fractal;
  f.gradient = gradient;
  f.post = post;
  f.cell = cell;
  for (NoiseConfig c : configs) f.configs[static_cast<std::size_t>(f.config_count++)] = c;
  return f;
}

const std::vector<BuiltinRow>& rows() {
  static const NoiseForm gradient = form(NoiseBasis::Gradient, {kSeed});
  static const NoiseForm dgradient = form(NoiseBasis::Gradient, {kSeed}, NoiseFractal::None, true);
  static const NoiseForm value = form(NoiseBasis::Value, {kSeed});
  static const NoiseForm value_linear = form(NoiseBasis::ValueLinear, {kSeed});
  static const NoiseForm value_gradient =
      form(NoiseBasis::ValueGradient, {NoiseConfig::GradientWeight, kSeed});
  static const NoiseForm simplex = form(NoiseBasis::Simplex, {kSeed});
  static const NoiseForm white = form(NoiseBasis::White, {kSeed});
  static const NoiseForm cellular = form(NoiseBasis::Cellular, {kSeed});
  static const NoiseForm cellular2 =
      form(NoiseBasis::Cellular, {kSeed}, NoiseFractal::None, false, Post::Cellular2);
  static const NoiseForm cellid = form(NoiseBasis::Cellular, {kSeed}, NoiseFractal::None, false,
                                       Post::None, NoiseCellReturn::CellId);
  static const NoiseForm cellhash =
      form(NoiseBasis::White, {kSeed}, NoiseFractal::None, false, Post::CellHash);
  static const NoiseForm periodic = [] {
    NoiseForm f = form(NoiseBasis::Gradient, {kSeed});
    f.periodic = true;
    return f;
  }();
  static const std::initializer_list<NoiseConfig> fractal_configs = {
      NoiseConfig::Octaves, NoiseConfig::Lacunarity, NoiseConfig::Gain, NoiseConfig::Offset};
  static const NoiseForm fbm = form(NoiseBasis::Gradient, fractal_configs, NoiseFractal::Fbm);
  static const NoiseForm turbulence =
      form(NoiseBasis::Gradient, fractal_configs, NoiseFractal::Turbulence);
  static const NoiseForm ridged = form(NoiseBasis::Gradient, fractal_configs, NoiseFractal::Ridged);
  static const NoiseForm hybrid = form(NoiseBasis::Gradient, fractal_configs, NoiseFractal::Hybrid);
  static const NoiseForm dfbm =
      form(NoiseBasis::Gradient, fractal_configs, NoiseFractal::Fbm, true);
  static const NoiseForm dturbulence =
      form(NoiseBasis::Gradient, fractal_configs, NoiseFractal::Turbulence, true);
  // Periodic fractals: the period (in first-octave cells) comes right after the point; every
  // octave's lattice repeats over it, which needs a whole-number lacunarity (2 by default).
  static const NoiseForm pfbm = [] {
    NoiseForm f = form(NoiseBasis::Gradient, fractal_configs, NoiseFractal::Fbm);
    f.periodic = true;
    f.default_lacunarity = 2.0f;
    return f;
  }();
  static const NoiseForm pturbulence = [] {
    NoiseForm f = form(NoiseBasis::Gradient, fractal_configs, NoiseFractal::Turbulence);
    f.periodic = true;
    f.default_lacunarity = 2.0f;
    return f;
  }();
  static const NoiseForm warp = form(
      NoiseBasis::Gradient, {NoiseConfig::WarpAmplitude, NoiseConfig::WarpFrequency, kSeed});
  static const NoiseForm vecnoise =
      form(NoiseBasis::Gradient, {}, NoiseFractal::None, false, Post::VecNoise);

  auto noise = [](std::string_view name, std::string_view sig, const NoiseForm& f, int min_n = 1) {
    return BuiltinRow{name, sig, Lower::Noise, Op::Noise, &f, min_n, false};
  };
  auto map = [](std::string_view name, std::string_view sig, Op op) {
    return BuiltinRow{name, sig, Lower::Map, op, nullptr, 1, true};
  };
  auto special = [](std::string_view name, std::string_view sig, Lower lower, Op op = Op::Mov,
                    bool foldable = true) {
    return BuiltinRow{name, sig, lower, op, nullptr, 1, foldable};
  };

  auto texture = [](std::string_view name, std::string_view sig, ir::TextureMode mode) {
    return BuiltinRow{name, sig, Lower::Texture, Op::Texture, nullptr, 1, false, mode};
  };
  using ir::TextureMode;

  static const std::vector<BuiltinRow> table = {
      // Angle and trigonometry.
      special("radians", "TT", Lower::Radians), special("degrees", "TT", Lower::Degrees),
      map("sin", "TT", Op::Sin), map("cos", "TT", Op::Cos), map("tan", "TT", Op::Tan),
      map("asin", "TT", Op::Asin), map("acos", "TT", Op::Acos), map("atan", "TTT", Op::Atan2),
      map("atan", "TT", Op::Atan), map("sinh", "TT", Op::Sinh), map("cosh", "TT", Op::Cosh),
      map("tanh", "TT", Op::Tanh), map("asinh", "TT", Op::Asinh), map("acosh", "TT", Op::Acosh),
      map("atanh", "TT", Op::Atanh),
      // Exponential.
      map("pow", "TTT", Op::Pow), map("exp", "TT", Op::Exp), map("log", "TT", Op::Log),
      map("exp2", "TT", Op::Exp2), map("log2", "TT", Op::Log2), map("sqrt", "TT", Op::Sqrt),
      map("inversesqrt", "TT", Op::InvSqrt),
      // Common.
      map("abs", "TT", Op::FAbs), map("abs", "II", Op::IAbs), map("sign", "TT", Op::FSign),
      map("sign", "II", Op::ISign), map("floor", "TT", Op::Floor), map("trunc", "TT", Op::Trunc),
      map("round", "TT", Op::Round), map("roundEven", "TT", Op::RoundEven),
      map("ceil", "TT", Op::Ceil), map("fract", "TT", Op::Fract), map("mod", "TTT", Op::FMod),
      map("mod", "TTf", Op::FMod), special("modf", "TT&T", Lower::Modf),
      map("min", "TTT", Op::FMin), map("min", "TTf", Op::FMin), map("min", "III", Op::IMin),
      map("min", "IIi", Op::IMin), map("max", "TTT", Op::FMax), map("max", "TTf", Op::FMax),
      map("max", "III", Op::IMax), map("max", "IIi", Op::IMax), map("clamp", "TTTT", Op::Clamp),
      map("clamp", "TTff", Op::Clamp), special("clamp", "IIII", Lower::IClamp),
      special("clamp", "IIii", Lower::IClamp), map("mix", "TTTT", Op::Mix),
      map("mix", "TTTf", Op::Mix), special("mix", "TTTB", Lower::MixBool),
      map("step", "TTT", Op::Step), map("step", "TfT", Op::Step),
      map("smoothstep", "TTTT", Op::Smoothstep), map("smoothstep", "TffT", Op::Smoothstep),
      map("isnan", "BT", Op::IsNan), map("isinf", "BT", Op::IsInf),
      map("floatBitsToInt", "IT", Op::FBits), map("intBitsToFloat", "TI", Op::BitsF),
      // Geometric.
      special("length", "fT", Lower::Length), special("distance", "fTT", Lower::Distance),
      special("dot", "fTT", Lower::Dot), special("cross", "333", Lower::Cross),
      special("normalize", "TT", Lower::Normalize),
      special("faceforward", "TTTT", Lower::FaceForward),
      special("reflect", "TTT", Lower::Reflect), special("refract", "TTTf", Lower::Refract),
      // Matrix.
      map("matrixCompMult", "MMM", Op::FMul), special("outerProduct", "Mrc", Lower::OuterProduct),
      special("transpose", "NM", Lower::Transpose),
      special("determinant", "fS", Lower::Determinant), special("inverse", "SS", Lower::Inverse),
      // Vector relational.
      map("lessThan", "ZVV", Op::FLt), map("lessThan", "ZJJ", Op::ILt),
      map("lessThanEqual", "ZVV", Op::FLe), map("lessThanEqual", "ZJJ", Op::ILe),
      map("greaterThan", "ZVV", Op::FGt), map("greaterThan", "ZJJ", Op::IGt),
      map("greaterThanEqual", "ZVV", Op::FGe), map("greaterThanEqual", "ZJJ", Op::IGe),
      map("equal", "ZVV", Op::FEq), map("equal", "ZJJ", Op::IEq), map("equal", "ZZZ", Op::BEq),
      map("notEqual", "ZVV", Op::FNe), map("notEqual", "ZJJ", Op::INe),
      map("notEqual", "ZZZ", Op::BXor), special("any", "bZ", Lower::Any),
      special("all", "bZ", Lower::All), map("not", "ZZ", Op::BNot),
      // Derivatives.
      special("dFdx", "TT", Lower::Map, Op::DFdx, false),
      special("dFdy", "TT", Lower::Map, Op::DFdy, false),
      special("fwidth", "TT", Lower::Fwidth, Op::Mov, false),
      // Image textures (GLSL ES 3.00's names and 1.00's), filtered as GL filters.
      texture("texture", "4s2", TextureMode::Implicit), texture("texture", "4s2f", TextureMode::Bias),
      texture("texture2D", "4s2", TextureMode::Implicit), texture("texture2D", "4s2f", TextureMode::Bias),
      texture("textureLod", "4s2f", TextureMode::Lod), texture("texture2DLod", "4s2f", TextureMode::Lod),
      texture("textureGrad", "4s222", TextureMode::Grad), texture("texture2DGradEXT", "4s222", TextureMode::Grad),
      texture("texelFetch", "4sji", TextureMode::Fetch), texture("textureSize", "jsi", TextureMode::Size),
      // Texture building blocks.
      map("pulse", "TTTT", Op::Pulse), map("pulse", "TffT", Op::Pulse),
      map("boxstep", "TTTT", Op::Boxstep), map("boxstep", "TffT", Op::Boxstep),
      map("bias", "TTT", Op::Bias), map("bias", "TfT", Op::Bias), map("gain", "TTT", Op::Gain),
      map("gain", "TfT", Op::Gain), map("gammacorrect", "TTT", Op::GammaCorrect),
      map("gammacorrect", "TfT", Op::GammaCorrect),
      special("filteredstep", "TTT", Lower::FilteredStep, Op::FilteredStep, false),
      special("filteredstep", "TfT", Lower::FilteredStep, Op::FilteredStep, false),
      special("filteredpulse", "TTTT", Lower::FilteredPulse, Op::FilteredPulse, false),
      special("filteredpulse", "TffT", Lower::FilteredPulse, Op::FilteredPulse, false),
      // Noise.
      noise("noise", "fT", gradient), noise("noise", "fTi", gradient),
      noise("dnoise", "TT", dgradient), noise("dnoise", "TTi", dgradient),
      noise("vnoise", "fT", value), noise("vnoise", "fTi", value),
      noise("vlnoise", "fT", value_linear), noise("vlnoise", "fTi", value_linear),
      noise("vgnoise", "fTf", value_gradient), noise("vgnoise", "fTfi", value_gradient),
      noise("snoise", "fT", simplex, 2), noise("snoise", "fTi", simplex, 2),
      noise("wnoise", "fT", white), noise("wnoise", "fTi", white),
      noise("cellular", "fT", cellular), noise("cellular", "fTi", cellular),
      noise("cellular2", "2T", cellular2), noise("cellular2", "2Ti", cellular2),
      noise("cellid", "fT", cellid), noise("cellid", "fTi", cellid),
      noise("cellhash", "fT", cellhash), noise("cellhash", "fTi", cellhash),
      noise("pnoise", "fTT", periodic), noise("pnoise", "fTI", periodic),
      noise("pnoise", "fTTi", periodic), noise("pnoise", "fTIi", periodic),
      noise("fbm", "fT", fbm), noise("fbm", "fTf", fbm), noise("fbm", "fTfff", fbm),
      noise("turbulence", "fT", turbulence), noise("turbulence", "fTf", turbulence),
      noise("turbulence", "fTfff", turbulence),
      noise("ridged", "fT", ridged), noise("ridged", "fTf", ridged),
      noise("ridged", "fTfff", ridged), noise("ridged", "fTffff", ridged),
      noise("hybrid", "fT", hybrid), noise("hybrid", "fTf", hybrid),
      noise("hybrid", "fTfff", hybrid), noise("hybrid", "fTffff", hybrid),
      noise("dfbm", "TT", dfbm), noise("dfbm", "TTf", dfbm), noise("dfbm", "TTfff", dfbm),
      noise("dturbulence", "TT", dturbulence), noise("dturbulence", "TTf", dturbulence),
      noise("dturbulence", "TTfff", dturbulence),
      noise("pfbm", "fTT", pfbm), noise("pfbm", "fTI", pfbm), noise("pfbm", "fTTf", pfbm),
      noise("pfbm", "fTIf", pfbm), noise("pfbm", "fTTfff", pfbm), noise("pfbm", "fTIfff", pfbm),
      noise("pturbulence", "fTT", pturbulence), noise("pturbulence", "fTI", pturbulence),
      noise("pturbulence", "fTTf", pturbulence), noise("pturbulence", "fTIf", pturbulence),
      noise("pturbulence", "fTTfff", pturbulence), noise("pturbulence", "fTIfff", pturbulence),
      noise("warp", "fTff", warp), noise("warp", "fTffi", warp),
      noise("vecnoise", "33", vecnoise),
  };
  return table;
}

const std::unordered_map<std::string_view, std::vector<const BuiltinRow*>>& by_name() {
  static const auto map = [] {
    std::unordered_map<std::string_view, std::vector<const BuiltinRow*>> m;
    for (const BuiltinRow& row : rows()) m[row.name].push_back(&row);
    return m;
  }();
  return map;
}

// The letters of a signature without '&' markers; out[i] says whether letter i is `out`.
std::string letters(std::string_view sig, std::vector<bool>* out = nullptr) {
  std::string result;
  bool pending = false;
  for (char c : sig) {
    if (c == '&') {
      pending = true;
      continue;
    }
    result += c;
    if (out) out->push_back(pending);
    pending = false;
  }
  return result;
}

std::string_view generic_name(char letter) {
  switch (letter) {
    case 'T': return "genType";
    case 'I': return "genIType";
    case 'B': return "genBType";
    case 'f': return "float";
    case 'i': return "int";
    case 'b': return "bool";
    case 'V': return "vec";
    case 'J': return "ivec";
    case 'Z': return "bvec";
    case '2': return "vec2";
    case '3': return "vec3";
    case '4': return "vec4";
    case 'M':
    case 'N':
    case 'S': return "mat";
    case 'r':
    case 'c': return "vec";
    case 's': return "sampler2D";
    case 'j': return "ivec2";
    default: return "?";
  }
}

}  // namespace

const std::vector<const BuiltinRow*>& builtin_overloads(std::string_view name) {
  static const std::vector<const BuiltinRow*> none;
  const auto& map = by_name();
  auto it = map.find(name);
  return it == map.end() ? none : it->second;
}

bool is_builtin_name(std::string_view name) { return by_name().count(name) > 0; }

namespace {

// Edits (insertions, deletions, substitutions and swaps of neighbours) from a to b: the optimal
// string alignment distance, which counts the typo "nosie" for "noise" as one edit.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

std::string nearest_builtin_name(std::string_view name) {
  if (name.size() > 64) return "";
  const std::size_t limit = std::min<std::size_t>(2, std::max<std::size_t>(1, name.size() / 3));
  std::string best;
  std::size_t best_distance = limit + 1;
  auto consider = [&](std::string_view candidate) {
    const std::size_t d = edit_distance(name, candidate);
    // Ties go to the alphabetically first name, so that the hint does not depend on hashing.
    if (d < best_distance || (d == best_distance && candidate < best)) best_distance = d, best = candidate;
  };
  for (const auto& [candidate, rows] : by_name()) consider(candidate);
  consider("spline");
  return best_distance <= limit ? best : "";
}

int builtin_param_count(const BuiltinRow& row) {
  return static_cast<int>(letters(row.signature).size()) - 1;
}

Type builtin_type(const BuiltinRow& row, int index, const BuiltinShape& s, bool* is_out) {
  std::vector<bool> outs;
  const std::string sig = letters(row.signature, &outs);
  const auto at = static_cast<std::size_t>(index + 1);
  if (is_out) *is_out = outs[at];
  switch (sig[at]) {
    case 'T':
    case 'V': return Type::vector(Base::Float, s.n);
    case 'I':
    case 'J': return Type::vector(Base::Int, s.n);
    case 'B':
    case 'Z': return Type::vector(Base::Bool, s.n);
    case 'f': return Type::scalar(Base::Float);
    case 'i': return Type::scalar(Base::Int);
    case 'b': return Type::scalar(Base::Bool);
    case '2': return Type::vector(Base::Float, 2);
    case '3': return Type::vector(Base::Float, 3);
    case '4': return Type::vector(Base::Float, 4);
    case 'M': return Type::matrix(s.cols, s.rows);
    case 'N': return Type::matrix(s.rows, s.cols);
    case 'S': return Type::matrix(s.n, s.n);
    case 'r': return Type::vector(Base::Float, s.rows);
    case 'c': return Type::vector(Base::Float, s.cols);
    case 's': return Type::scalar(Base::Sampler2D);
    case 'j': return Type::vector(Base::Int, 2);
    default: return Type::error();
  }
}

std::vector<BuiltinShape> builtin_shapes(const BuiltinRow& row, bool ignore_min_n) {
  const std::string sig = letters(row.signature);
  bool generic = false, vector_only = false, matrix = false, square = false;
  for (char c : sig) {
    if (c == 'T' || c == 'I' || c == 'B') generic = true;
    if (c == 'V' || c == 'J' || c == 'Z') vector_only = generic = true;
    if (c == 'M' || c == 'N' || c == 'r' || c == 'c') matrix = true;
    if (c == 'S') square = true;
  }
  std::vector<BuiltinShape> shapes;
  if (matrix) {
    for (int cols = 2; cols <= 4; ++cols)
      for (int rows = 2; rows <= 4; ++rows) shapes.push_back(BuiltinShape{1, cols, rows});
  } else if (square) {
    for (int n = 2; n <= 4; ++n) shapes.push_back(BuiltinShape{n, 0, 0});
  } else if (generic) {
    const int lo = vector_only ? 2 : (ignore_min_n ? 1 : row.min_n);
    for (int n = lo; n <= 4; ++n) shapes.push_back(BuiltinShape{n, 0, 0});
  } else {
    shapes.push_back(BuiltinShape{});
  }
  return shapes;
}

std::string builtin_generic_signature(const BuiltinRow& row) {
  std::vector<bool> outs;
  const std::string sig = letters(row.signature, &outs);
  std::string text = std::string(generic_name(sig[0])) + " " + std::string(row.name) + "(";
  for (std::size_t i = 1; i < sig.size(); ++i) {
    if (i > 1) text += ", ";
    if (outs[i]) text += "out ";
    text += generic_name(sig[i]);
  }
  return text + ")";
}

}  // namespace proctex::lang::detail
