#include "proctex/glsl/noise_glsl.h"

#include <cstdio>
#include <initializer_list>
#include <memory>
#include <string_view>
#include <utility>

#include "proctex/base/error.h"
#include "proctex/base/hash.h"
#include "proctex/noise/detail/basis_params.h"
#include "proctex/noise/detail/simplex_noise.h"
#include "proctex/noise/lattice.h"

// The GLSL below is a line-by-line port of the scalar reference in src/proctex/noise/detail/:
// each function names the C++ function it follows, and performs the same float operations in the
// same order (x - fl, lo + t (hi - lo), ...). GLSL templates use @KEY@ placeholders: @D@ the
// dimension, @K@ the 2^D corners of a cell, @S@ the seed's suffix (s0), @P@ "_periodic" or "".

namespace proctex::glsl {
namespace {

using Subs = std::initializer_list<std::pair<std::string_view, std::string>>;

// Replaces every @KEY@ of `subs` in `text`.
std::string fill(std::string_view text, Subs subs) {
  std::string out(text);
  for (const auto& [key, value] : subs) {
    const std::string token = "@" + std::string(key) + "@";
    for (std::size_t at = out.find(token); at != std::string::npos;
         at = out.find(token, at + value.size())) {
      out.replace(at, token.size(), value);
    }
  }
  return out;
}

// A float literal that reads back as the same float: "%.9g" (9 significant digits round-trip a
// binary32), with ".0" appended when that printed an integer.
std::string glsl_float(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string dims_text(int d) { return std::to_string(d); }
std::string seed_tag(std::uint32_t seed) { return "s" + std::to_string(seed); }

// noise.cpp warp_seed: the lattice seed of the warp's gradient noise along `axis`.
std::uint32_t warp_seed(std::uint32_t seed, int axis) {
  return static_cast<std::uint32_t>(mix64((static_cast<std::uint64_t>(seed) << 8) | 0x80u |
                                          static_cast<std::uint64_t>(axis)));
}

// ---------------------------------------------------------------------------------------------
// Per-seed tables (noise/lattice.cpp).

template <class T, class Format>
std::string table_text(const char* type, const std::string& name, const T* values, Format format) {
  std::string out = "const " + std::string(type) + " " + name + "[256] = " + type + "[256](";
  for (int i = 0; i < 256; ++i) {
    out += i % 8 == 0 ? "\n    " : " ";
    out += format(values[i]);
    if (i != 255) out += ',';
  }
  out += ");\n";
  return out;
}

void add_perm_table(std::uint32_t seed, Library& lib) {
  const std::string name = "ptl_perm_" + seed_tag(seed);
  if (lib.has(name)) return;
  auto lattice = noise::lattice_for_seed(seed);
  lib.add(name, "// Seed " + std::to_string(seed) +
                    "'s permutation of 0..255 (noise/lattice.cpp: Ken Perlin's for seed 0, a\n"
                    "// shuffle by the seed otherwise). The CPU doubles it to 512 entries; the "
                    "shader masks indices with & 255.\n" +
                    table_text("int", name, lattice->perm, [](std::int32_t v) {
                      return std::to_string(v);
                    }));
}

void add_value_table(std::uint32_t seed, Library& lib) {
  const std::string name = "ptl_value_" + seed_tag(seed);
  if (lib.has(name)) return;
  auto lattice = noise::lattice_for_seed(seed);
  lib.add(name, "// Seed " + std::to_string(seed) +
                    "'s lattice values in [-1, 1] by hash (noise/lattice.cpp Lattice::value).\n" +
                    table_text("float", name, lattice->value, glsl_float));
}

void add_feature_table(std::uint32_t seed, int axis, Library& lib) {
  const std::string name = "ptl_feature" + std::to_string(axis) + "_" + seed_tag(seed);
  if (lib.has(name)) return;
  auto lattice = noise::lattice_for_seed(seed);
  lib.add(name, "// Seed " + std::to_string(seed) + "'s cellular feature-point offsets in [0, 1) along axis " +
                    std::to_string(axis) + " (noise/lattice.cpp Lattice::feature).\n" +
                    table_text("float", name, lattice->feature[axis], glsl_float));
}

// ---------------------------------------------------------------------------------------------
// Seed-independent helpers.

void add_lerp(Library& lib) {
  lib.add("ptl_lerp", R"(// lattice_math.h lerp: a + t (b - a), written out (GLSL's mix() is a (1 - t) + b t).
float ptl_lerp(float t, float a, float b) { return a + t * (b - a); }
vec4 ptl_lerp(float t, vec4 a, vec4 b) { return a + t * (b - a); }
)");
}

void add_fades(Library& lib, bool quintic) {
  if (quintic) {
    lib.add("ptl_fade_quintic", R"(// lattice_math.h: Ken Perlin's quintic fade 6t^5 - 15t^4 + 10t^3 as in his reference, and
// its derivative 30t^2(t-1)^2.
vec4 ptl_fade_quintic(vec4 t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
vec4 ptl_fade_quintic_derivative(vec4 t) { return 30.0 * t * t * (t * (t - 2.0) + 1.0); }
)");
  } else {
    lib.add("ptl_fade_cubic", R"(// lattice_math.h: the cubic Hermite fade 3t^2 - 2t^3 (smoothstep) and its derivative.
vec4 ptl_fade_cubic(vec4 t) { return t * t * (3.0 - 2.0 * t); }
vec4 ptl_fade_cubic_derivative(vec4 t) { return 6.0 * t * (1.0 - t); }
)");
  }
}

void add_basis_struct(Library& lib) {
  lib.add("ptl_Basis", R"(// noise/detail/basis_params.h BasisParams: what a basis needs at one octave, resolved from the
// run-time config as noise.cpp's make_basis() and compile() do. Points and periods are vec4/ivec4
// whose components past the site's dims are 0.
struct ptl_Basis {
  bool periodic;          // some axis has a period
  ivec4 period;           // lattice period per axis, in cells; 256 (the permutation's) without one
  ivec3 simplex_period;   // periodic simplex noise: lattice periods, multiples of 3
  vec3 simplex_scale;     // ... and the factors that map the requested periods onto them
  float gradient_weight;  // value-gradient noise
  float jitter;           // cellular noise
};

// noise.cpp set_simplex_periods: period Q uses a lattice of 3 round(Q/3) cells (at least 3)
// scaled onto Q; an axis without a period gets 768, a multiple of 3 and of 256.
void ptl_set_simplex_periods(inout ptl_Basis bp, ivec4 periods, int dims) {
  for (int a = 0; a < 3; ++a) {
    int want = a < dims ? periods[a] : 0;
    // round(Q / 3) in integers: Q / 3 is never halfway between two integers.
    int cells = want > 0 ? max(3, 3 * ((want + 1) / 3)) : 768;
    bp.simplex_period[a] = cells;
    bp.simplex_scale[a] = want > 0 ? float(cells) / float(want) : 1.0;
  }
}

// noise.cpp make_basis: `period` holds the requested periods, 0 where an axis has none.
ptl_Basis ptl_make_basis(int dims, ivec4 period, float gradient_weight, float jitter) {
  ptl_Basis bp;
  bp.periodic = false;
  bp.period = ivec4(256);
  for (int a = 0; a < dims; ++a) {
    if (period[a] != 0) bp.periodic = true;
    if (period[a] > 0) bp.period[a] = period[a];
  }
  ptl_set_simplex_periods(bp, period, dims);
  bp.gradient_weight = gradient_weight;
  bp.jitter = jitter;
  return bp;
}
)");
}

void add_octave_basis(Library& lib) {
  add_basis_struct(lib);
  lib.add("ptl_octave_basis", R"(// noise.cpp compile(): a tileable fractal's octave i has the requested periods times
// period_scale = lacunarity^i (an integer; the CPU bounds the product by 2^20).
ptl_Basis ptl_octave_basis(ptl_Basis base, ivec4 period, int period_scale, int dims) {
  ptl_Basis bp = base;
  ivec4 scaled = ivec4(0);
  for (int a = 0; a < dims; ++a) {
    if (period[a] > 0) {
      scaled[a] = period[a] * period_scale;
      bp.period[a] = scaled[a];
    }
  }
  ptl_set_simplex_periods(bp, scaled, dims);
  return bp;
}
)");
}

void add_split(Library& lib) {
  lib.add("ptl_split_point", R"(// lattice_math.h split_axis per axis of p: c0 the cell modulo 256 (the permutation's period),
// c1 the next cell, f the fraction of p in the cell. The float arithmetic is exact, as on the CPU,
// so int() only sees values in [0, 256). pc = c0 (the periodic variant's cell before masking).
void ptl_split_point(vec4 p, int dims, out ivec4 c0, out ivec4 c1, out vec4 f, out ivec4 pc) {
  c0 = ivec4(0);
  c1 = ivec4(0);
  f = vec4(0.0);
  for (int a = 0; a < dims; ++a) {
    float fl = floor(p[a]);
    float reduced = fl - 256.0 * floor(fl * (1.0 / 256.0));
    c0[a] = int(reduced) & 255;
    c1[a] = (c0[a] + 1) & 255;
    f[a] = p[a] - fl;
  }
  pc = c0;
}
)");
}

void add_floor_mod(Library& lib) {
  lib.add("ptl_floor_mod", R"(// fl mod m in [0, m) for an integral float fl with |fl| >= 2^31, where int() is undefined: the
// remainder by exact subtractions of m 2^j, largest j first (exact by Sterbenz's lemma, as
// m 2^j <= r < m 2^(j+1) before each). Rarely run; bounded for non-finite fl.
int ptl_floor_mod_large(float fl, int m) {
  float r = abs(fl);
  float fm = float(m);
  int k = clamp(((floatBitsToInt(r) >> 23) & 255) - ((floatBitsToInt(fm) >> 23) & 255), 0, 127);
  float y = fm * intBitsToFloat((k + 127) << 23);  // fm 2^k, the exponent of r
  if (y > r) y *= 0.5;
  for (int i = 0; i < 160; ++i) {
    if (y < fm) break;
    if (r >= y) r -= y;
    y *= 0.5;
  }
  int rest = int(r);
  return (fl >= 0.0 || rest == 0) ? rest : m - rest;
}

// floor(x) (an integral float fl) modulo m >= 1, in [0, m): what lattice_math.h
// split_axis_periodic computes in double. GLSL's % is undefined for negative operands, so a
// negative n uses ~n = -n - 1 >= 0.
int ptl_floor_mod(float fl, int m) {
  if (abs(fl) < 2147483648.0) {
    int n = int(fl);
    return n >= 0 ? n % m : m - 1 - (~n) % m;
  }
  return ptl_floor_mod_large(fl, m);
}
)");
}

void add_split_periodic(Library& lib) {
  add_basis_struct(lib);
  add_floor_mod(lib);
  lib.add("ptl_split_point_periodic", R"(// lattice_math.h split_axis_periodic per axis of p: the lattice repeats every period[a] cells;
// pc the cell within the period, c0 and c1 it and the next cell masked to the permutation.
void ptl_split_point_periodic(vec4 p, int dims, ivec4 period, out ivec4 c0, out ivec4 c1,
                              out vec4 f, out ivec4 pc) {
  c0 = ivec4(0);
  c1 = ivec4(0);
  f = vec4(0.0);
  pc = ivec4(0);
  for (int a = 0; a < dims; ++a) {
    float fl = floor(p[a]);
    int cell = ptl_floor_mod(fl, period[a]);
    cell = (cell >= 0 && cell < period[a]) ? cell : 0;  // only a non-finite x lands outside
    int next = cell + 1 == period[a] ? 0 : cell + 1;
    pc[a] = cell;
    c0[a] = cell & 255;
    c1[a] = next & 255;
    f[a] = p[a] - fl;
  }
}
)");
}

// The call that splits p into cells for a basis function's body.
std::string split_call(int d, bool periodic) {
  return periodic ? "ptl_split_point_periodic(p, " + dims_text(d) + ", bp.period, c0, c1, f, pc);"
                  : "ptl_split_point(p, " + dims_text(d) + ", c0, c1, f, pc);";
}
void add_split_for(bool periodic, Library& lib) {
  if (periodic) {
    add_split_periodic(lib);
  } else {
    add_split(lib);
  }
}

void add_corner_cell(Library& lib) {
  lib.add("ptl_corner_cell", R"(// lattice_noise.h corner_hash: corner k of a cell has axis a at c1 when bit a of k is set, else at c0.
ivec4 ptl_corner_cell(ivec4 c0, ivec4 c1, int k) {
  ivec4 upper = (ivec4(k) >> ivec4(0, 1, 2, 3)) & 1;
  return c0 + upper * (c1 - c0);
}
)");
}

void add_reduce_corners(int d, Library& lib) {
  add_lerp(lib);
  lib.add("ptl_reduce_corners" + dims_text(d),
          fill(R"(// lattice_math.h reduce_corners for @D@D: the @K@ corner values reduced to one by nested lerps, axis
// 0 innermost (the order of Perlin's reference), carrying the analytic gradient along: the lerp
// of the corner gradients plus the fade's derivative times the difference along the axis.
float ptl_reduce_corners@D@(float value[@K@], vec4 corner_grad[@K@], vec4 s, vec4 ds, out vec4 grad) {
  for (int a = 0; a < @D@; ++a) {
    int count = @K@ >> (a + 1);
    for (int k = 0; k < count; ++k) {
      float lo = value[2 * k];
      float hi = value[2 * k + 1];
      vec4 g = ptl_lerp(s[a], corner_grad[2 * k], corner_grad[2 * k + 1]);
      g[a] = g[a] + ds[a] * (hi - lo);
      corner_grad[k] = g;
      value[k] = ptl_lerp(s[a], lo, hi);
    }
  }
  grad = corner_grad[0];
  return value[0];
}
)",
               {{"D", dims_text(d)}, {"K", std::to_string(1 << d)}}));
}

void add_corner_gradient(int d, Library& lib) {
  const std::string name = "ptl_corner_gradient" + dims_text(d);
  switch (d) {
    case 1:
      lib.add(name, R"(// corner_gradients.h 1D: 16 slopes +-1/8 ... +-1 chosen by the corner's hash h; returns g d.x.
float ptl_corner_gradient1(int h, vec4 d, out vec4 g) {
  float slope = float((h & 7) + 1) * 0.125;
  bool negative = (h & 8) != 0;
  g = vec4(negative ? -slope : slope, 0.0, 0.0, 0.0);
  return negative ? -slope * d.x : slope * d.x;
}
)");
      return;
    case 2:
      lib.add(name, fill(R"(// corner_gradients.h 2D: eight unit vectors 45 degrees apart, k = h & 7 at angle 45k degrees:
// bit 2 negates, m = h & 3 picks (1,0), (s,s), (0,1), (-s,s) with s = 1/sqrt(2). Returns g . d.
float ptl_corner_gradient2(int h, vec4 d, out vec4 g) {
  const float s = @S@;
  int m = h & 3;
  bool diagonal = (m & 1) != 0;
  float upper = float(m >> 1);
  float ax = diagonal ? ((m & 2) != 0 ? -s : s) : 1.0 - upper;
  float ay = diagonal ? s : upper;
  bool flip = (h & 4) != 0;
  float gx = flip ? -ax : ax;
  float gy = flip ? -ay : ay;
  g = vec4(gx, gy, 0.0, 0.0);
  return gx * d.x + gy * d.y;
}
)",
                         {{"S", glsl_float(0.70710678118654752f)}}));
      return;
    case 3:
      lib.add(name, R"(// corner_gradients.h 3D: Ken Perlin's grad() from ImprovedNoise (2002), the 12 cube-edge
// directions with 4 repeated to fill 16 hash values, computed as his reference does. Returns g . d.
float ptl_corner_gradient3(int hash, vec4 d, out vec4 g) {
  int h = hash & 15;
  bool u_is_x = h < 8;
  bool v_is_y = h < 4;
  bool v_is_x = !v_is_y && (h == 12 || h == 14);
  float u = u_is_x ? d.x : d.y;
  float v = v_is_y ? d.y : (v_is_x ? d.x : d.z);
  bool neg_u = (h & 1) != 0;
  bool neg_v = (h & 2) != 0;
  float su = neg_u ? -1.0 : 1.0;
  float sv = neg_v ? -1.0 : 1.0;
  g = vec4((u_is_x ? su : 0.0) + (v_is_x ? sv : 0.0), (u_is_x ? 0.0 : su) + (v_is_y ? sv : 0.0),
           (!v_is_y && !v_is_x) ? sv : 0.0, 0.0);
  return (neg_u ? -u : u) + (neg_v ? -v : v);
}
)");
      return;
    default:
      lib.add(name, R"(// corner_gradients.h 4D: the 32 edge directions of the 4-cube (one component 0, the others
// +-1): bits 3-4 of h pick the zero axis, bits 0-2 in order the signs of the other axes.
float ptl_corner_gradient4(int h, vec4 d, out vec4 g) {
  int zero_axis = (h >> 3) & 3;
  for (int a = 0; a < 4; ++a) {
    int sign_bit = (h >> (a > zero_axis ? a - 1 : a)) & 1;
    g[a] = a == zero_axis ? 0.0 : (sign_bit != 0 ? -1.0 : 1.0);
  }
  return ((g.x * d.x + g.y * d.y) + g.z * d.z) + g.w * d.w;
}
)");
      return;
  }
}

void add_hash(std::uint32_t seed, Library& lib) {
  add_perm_table(seed, lib);
  lib.add("ptl_hash_" + seed_tag(seed),
          fill(R"(// lattice_math.h hash_cell over seed @SEED@'s permutation: Perlin's perm[perm[perm[x] + y] + z] ...,
// axes in order x, y, z, w; each coordinate in [0, 255].
int ptl_hash_@S@(ivec4 c, int dims) {
  int h = ptl_perm_@S@[c.x & 255];
  for (int a = 1; a < dims; ++a) h = ptl_perm_@S@[(h + c[a]) & 255];
  return h;
}
)",
               {{"S", seed_tag(seed)}, {"SEED", std::to_string(seed)}}));
}

// ---------------------------------------------------------------------------------------------
// Bases (lattice_noise.h, simplex_noise.h, simplex_periodic.h, cellular_noise.h). Each is
//   float NAME(vec4 p, ptl_Basis bp, out vec4 grad)

std::string periodic_tag(bool periodic) { return periodic ? "_periodic" : ""; }

Subs::value_type sub(std::string_view key, std::string value) { return {key, std::move(value)}; }

std::string add_white(int d, bool periodic, std::uint32_t seed, Library& lib) {
  add_basis_struct(lib);
  add_split_for(periodic, lib);
  add_hash(seed, lib);
  add_value_table(seed, lib);
  const std::string name = "ptl_white" + dims_text(d) + periodic_tag(periodic) + "_" + seed_tag(seed);
  lib.add(name, fill(R"(// lattice_noise.h white_noise: the random value of the cell containing p (constant inside a
// cell, so the gradient is 0).
float @NAME@(vec4 p, ptl_Basis bp, out vec4 grad) {
  ivec4 c0, c1, pc;
  vec4 f;
  @SPLIT@
  grad = vec4(0.0);
  return ptl_value_@S@[ptl_hash_@S@(c0, @D@)];
}
)",
                     {sub("NAME", name), sub("SPLIT", split_call(d, periodic)), sub("S", seed_tag(seed)),
                      sub("D", dims_text(d))}));
  return name;
}

std::string add_value(int d, bool periodic, bool cubic, std::uint32_t seed, Library& lib) {
  add_basis_struct(lib);
  add_split_for(periodic, lib);
  if (cubic) add_fades(lib, false);
  add_corner_cell(lib);
  add_hash(seed, lib);
  add_value_table(seed, lib);
  add_reduce_corners(d, lib);
  const std::string name = std::string(cubic ? "ptl_value" : "ptl_value_linear") + dims_text(d) +
                           periodic_tag(periodic) + "_" + seed_tag(seed);
  lib.add(name, fill(R"(// lattice_noise.h value_noise (@KIND@): random lattice values interpolated@HOW@.
float @NAME@(vec4 p, ptl_Basis bp, out vec4 grad) {
  ivec4 c0, c1, pc;
  vec4 f;
  @SPLIT@
  vec4 s = @FADE@;
  vec4 ds = @DFADE@;
  float value[@K@];
  vec4 corner_grad[@K@];
  for (int k = 0; k < @K@; ++k) {
    value[k] = ptl_value_@S@[ptl_hash_@S@(ptl_corner_cell(c0, c1, k), @D@)];
    corner_grad[k] = vec4(0.0);
  }
  return ptl_reduce_corners@D@(value, corner_grad, s, ds, grad);
}
)",
                     {sub("NAME", name), sub("KIND", cubic ? "cubic" : "linear"),
                      sub("HOW", cubic ? " with the cubic fade" : " (multi)linearly"),
                      sub("FADE", cubic ? "ptl_fade_cubic(f)" : "f"),
                      sub("DFADE", cubic ? "ptl_fade_cubic_derivative(f)" : "vec4(1.0)"),
                      sub("SPLIT", split_call(d, periodic)), sub("S", seed_tag(seed)),
                      sub("D", dims_text(d)), sub("K", std::to_string(1 << d))}));
  return name;
}

std::string add_gradient(int d, bool periodic, std::uint32_t seed, Library& lib) {
  add_basis_struct(lib);
  add_split_for(periodic, lib);
  add_fades(lib, true);
  add_corner_cell(lib);
  add_hash(seed, lib);
  add_corner_gradient(d, lib);
  add_reduce_corners(d, lib);
  const std::string name = "ptl_gradient" + dims_text(d) + periodic_tag(periodic) + "_" + seed_tag(seed);
  const float scale = noise::detail::kGradientScale[d];
  const std::string scaling =
      scale == 1.0f ? "  return n;  // 3D keeps Perlin's reference values\n"
                    : "  // basis_params.h kGradientScale: scales the noise to [-1, 1].\n  grad *= " +
                          glsl_float(scale) + ";\n  return n * " + glsl_float(scale) + ";\n";
  lib.add(name, fill(R"(// lattice_noise.h gradient_noise (Perlin 2002): each corner contributes g . (p - corner),
// interpolated with the quintic fade. Zero at every lattice point.
float @NAME@(vec4 p, ptl_Basis bp, out vec4 grad) {
  ivec4 c0, c1, pc;
  vec4 f;
  @SPLIT@
  vec4 s = ptl_fade_quintic(f);
  vec4 ds = ptl_fade_quintic_derivative(f);
  float value[@K@];
  vec4 corner_grad[@K@];
  for (int k = 0; k < @K@; ++k) {
    // The offset from the corner: f - 1 along the axes where the corner is the upper one.
    vec4 d = f - vec4((ivec4(k) >> ivec4(0, 1, 2, 3)) & 1);
    value[k] = ptl_corner_gradient@D@(ptl_hash_@S@(ptl_corner_cell(c0, c1, k), @D@), d, corner_grad[k]);
  }
  float n = ptl_reduce_corners@D@(value, corner_grad, s, ds, grad);
@SCALING@}
)",
                     {sub("NAME", name), sub("SPLIT", split_call(d, periodic)), sub("S", seed_tag(seed)),
                      sub("D", dims_text(d)), sub("K", std::to_string(1 << d)),
                      sub("SCALING", scaling)}));
  return name;
}

std::string add_value_gradient(int d, bool periodic, std::uint32_t seed, Library& lib) {
  const std::string value = add_value(d, periodic, true, seed, lib);
  const std::string gradient = add_gradient(d, periodic, seed, lib);
  const std::string name =
      "ptl_value_gradient" + dims_text(d) + periodic_tag(periodic) + "_" + seed_tag(seed);
  lib.add(name, fill(R"(// lattice_noise.h value_gradient_noise: (1 - w) value + w gradient, w = gradient_weight.
float @NAME@(vec4 p, ptl_Basis bp, out vec4 grad) {
  vec4 gv, gg;
  float v = @VALUE@(p, bp, gv);
  float g = @GRADIENT@(p, bp, gg);
  float w = bp.gradient_weight;
  grad = (1.0 - w) * gv + w * gg;
  return (1.0 - w) * v + w * g;
}
)",
                     {sub("NAME", name), sub("VALUE", value), sub("GRADIENT", gradient)}));
  return name;
}

void add_simplex_common(int d, Library& lib) {
  add_corner_gradient(d, lib);
  lib.add("ptl_simplex_rank", R"(// simplex_noise.h: rank[a] is how many axes have a larger x0 (ties broken by index); corner m
// of the simplex steps +1 along the m axes of largest x0.
ivec4 ptl_simplex_rank(vec4 x0, int dims) {
  ivec4 rank = ivec4(0);
  for (int a = 0; a < dims; ++a) {
    int r = 0;
    for (int b = 0; b < dims; ++b) {
      if (b != a && (x0[b] > x0[a] || (x0[b] == x0[a] && b < a))) r += 1;
    }
    rank[a] = r;
  }
  return rank;
}
)");
  lib.add("ptl_simplex_corner" + dims_text(d),
          fill(R"(// simplex_noise.h add_simplex_corner for @D@D: the corner's contribution (0.5 - r^2)^4 (g . d) at
// offset d (r2 = |d|^2) from the corner with hash h, added to n, and its derivative
// t^4 g - 8 t^3 (g . d) d added to grad.
void ptl_simplex_corner@D@(int h, vec4 d, float r2, inout float n, inout vec4 grad) {
  float t = max(0.5 - r2, 0.0);
  vec4 g;
  float gd = ptl_corner_gradient@D@(h, d, g);
  float t2 = t * t;
  float t4 = t2 * t2;
  n += t4 * gd;
  float radial = 8.0 * t2 * t * gd;
  grad += t4 * g - radial * d;
}
)",
               {sub("D", dims_text(d))}));
}

std::string add_simplex(int d, std::uint32_t seed, Library& lib) {
  add_simplex_common(d, lib);
  add_hash(seed, lib);
  const std::string name = "ptl_simplex" + dims_text(d) + "_" + seed_tag(seed);
  lib.add(name, fill(R"(// simplex_noise.h simplex_noise in @D@D (Perlin 2001 as formulated by Gustavson 2005, radius^2
// 0.5): skew to find the simplex's cell, rank the coordinates of p in it, sum the D + 1 corners.
float @NAME@(vec4 p, ptl_Basis bp, out vec4 grad) {
  const float F = @F@;  // skew (sqrt(D + 1) - 1) / D
  const float G = @G@;  // unskew (1 - 1 / sqrt(D + 1)) / D
  float sum = 0.0;
  for (int a = 0; a < @D@; ++a) sum += p[a];
  float skew = sum * F;
  vec4 cell = vec4(0.0);
  float cell_sum = 0.0;
  for (int a = 0; a < @D@; ++a) {
    cell[a] = floor(p[a] + skew);
    cell_sum += cell[a];
  }
  float unskew = cell_sum * G;
  vec4 x0 = vec4(0.0);
  ivec4 c0 = ivec4(0);
  for (int a = 0; a < @D@; ++a) {
    x0[a] = p[a] - (cell[a] - unskew);
    c0[a] = int(cell[a] - 256.0 * floor(cell[a] * (1.0 / 256.0)));
  }
  ivec4 rank = ptl_simplex_rank(x0, @D@);
  float n = 0.0;
  grad = vec4(0.0);
  for (int m = 0; m <= @D@; ++m) {
    float corner_shift = float(m) * G;
    vec4 d = vec4(0.0);
    ivec4 c = ivec4(0);
    float r2 = 0.0;
    for (int a = 0; a < @D@; ++a) {
      bool stepped = rank[a] < m;
      d[a] = x0[a] - (stepped ? 1.0 : 0.0) + corner_shift;
      c[a] = (c0[a] + (stepped ? 1 : 0)) & 255;
      r2 += d[a] * d[a];
    }
    ptl_simplex_corner@D@(ptl_hash_@S@(c, @D@), d, r2, n, grad);
  }
  // basis_params.h kSimplexScale: scales the noise to [-1, 1].
  grad *= @SCALE@;
  return n * @SCALE@;
}
)",
                     {sub("NAME", name), sub("F", glsl_float(noise::detail::kSimplexSkew[d])),
                      sub("G", glsl_float(noise::detail::kSimplexUnskew[d])),
                      sub("SCALE", glsl_float(noise::detail::kSimplexScale[d])), sub("S", seed_tag(seed)),
                      sub("D", dims_text(d))}));
  return name;
}

// Periodic simplex noise, 2D or 3D (simplex_periodic.h).
std::string add_simplex_periodic(int d, std::uint32_t seed, Library& lib) {
  add_basis_struct(lib);
  add_simplex_common(3, lib);
  add_hash(seed, lib);
  lib.add("ptl_wrap_index", R"(// simplex_periodic.h wrap_index: n mod m in [0, m) (m > 0), in integers with non-negative
// operands only (GLSL's % is undefined otherwise); ~n = -n - 1.
int ptl_wrap_index(int n, int m) { return n >= 0 ? n % m : m - 1 - (~n) % m; }

// simplex_periodic.h fold_index: a coordinate of the period box (r >= 0) folded into a
// permutation index.
int ptl_fold_index(int r) { return (r + (r >> 8) * 151) & 255; }
)");
  const std::string name3 = "ptl_simplex_periodic3_" + seed_tag(seed);
  lib.add(name3, fill(R"(// simplex_periodic.h simplex_periodic3: 3D simplex noise whose lattice points are hashed by
// their position modulo the period box (6 x unskewed coordinates modulo 6 x the lattice period),
// after scaling each axis onto a lattice period that is a multiple of 3.
float @NAME@(vec4 p_in, ptl_Basis bp, out vec4 grad) {
  const float F = @F@;  // skew 1/3
  const float G = @G@;  // unskew 1/6
  vec3 p = p_in.xyz * bp.simplex_scale;
  float skew = (p.x + p.y + p.z) * F;
  vec3 cell = floor(p + skew);
  ivec3 ci = ivec3(cell);
  float unskew = (cell.x + cell.y + cell.z) * G;
  vec4 x0 = vec4(p - (cell - unskew), 0.0);
  ivec4 rank = ptl_simplex_rank(x0, 3);
  float n = 0.0;
  vec4 g3 = vec4(0.0);
  for (int m = 0; m <= 3; ++m) {
    float corner_shift = float(m) * G;
    vec4 d = vec4(0.0);
    ivec3 lattice_point = ivec3(0);
    float r2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      bool stepped = rank[a] < m;
      d[a] = x0[a] - (stepped ? 1.0 : 0.0) + corner_shift;
      lattice_point[a] = ci[a] + (stepped ? 1 : 0);
      r2 += d[a] * d[a];
    }
    int lattice_sum = lattice_point.x + lattice_point.y + lattice_point.z;
    ivec4 c = ivec4(0);
    for (int a = 0; a < 3; ++a) {
      c[a] = ptl_fold_index(ptl_wrap_index(6 * lattice_point[a] - lattice_sum, 6 * bp.simplex_period[a]));
    }
    ptl_simplex_corner3(ptl_hash_@S@(c, 3), d, r2, n, g3);
  }
  // basis_params.h kSimplexScale, and the chain rule through the axis scaling.
  grad = vec4(g3.xyz * @SCALE@ * bp.simplex_scale, 0.0);
  return n * @SCALE@;
}
)",
                      {sub("NAME", name3), sub("F", glsl_float(noise::detail::kSimplexSkew[3])),
                       sub("G", glsl_float(noise::detail::kSimplexUnskew[3])),
                       sub("SCALE", glsl_float(noise::detail::kSimplexScale[3])), sub("S", seed_tag(seed))}));
  if (d == 3) return name3;
  const std::string name2 = "ptl_simplex_periodic2_" + seed_tag(seed);
  lib.add(name2, fill(R"(// simplex_periodic.h simplex_periodic<2>: the z = 0 slice of the 3D periodic simplex noise.
float @NAME@(vec4 p, ptl_Basis bp, out vec4 grad) {
  vec4 g3;
  float n = @NAME3@(vec4(p.xy, 0.0, 0.0), bp, g3);
  grad = vec4(g3.xy, 0.0, 0.0);
  return n;
}
)",
                      {sub("NAME", name2), sub("NAME3", name3)}));
  return name2;
}

// Simplex noise for a site: periodic sites switch at run time, as the CPU does (bp.periodic),
// because all-zero periods mean the ordinary simplex lattice.
std::string add_simplex_site_basis(int d, bool periodic, std::uint32_t seed, Library& lib) {
  add_basis_struct(lib);
  const std::string plain = add_simplex(d, seed, lib);
  if (!periodic) return plain;
  const std::string tiled = add_simplex_periodic(d, seed, lib);
  const std::string name = "ptl_simplex" + dims_text(d) + "_periodic_" + seed_tag(seed);
  lib.add(name, fill(R"(// evaluate_point.h basis_point: periodic simplex noise when some axis has a period, else the
// ordinary one.
float @NAME@(vec4 p, ptl_Basis bp, out vec4 grad) {
  if (bp.periodic) return @TILED@(p, bp, grad);
  return @PLAIN@(p, bp, grad);
}
)",
                     {sub("NAME", name), sub("TILED", tiled), sub("PLAIN", plain)}));
  return name;
}

const char* metric_tag(ir::NoiseMetric m) {
  switch (m) {
    case ir::NoiseMetric::Euclidean: return "euclidean";
    case ir::NoiseMetric::Manhattan: return "manhattan";
    case ir::NoiseMetric::Chebyshev: return "chebyshev";
  }
  return "euclidean";
}

const char* cell_tag(ir::NoiseCellReturn c) {
  switch (c) {
    case ir::NoiseCellReturn::F1: return "f1";
    case ir::NoiseCellReturn::F2: return "f2";
    case ir::NoiseCellReturn::F2MinusF1: return "f2_minus_f1";
    case ir::NoiseCellReturn::CellId: return "id";
  }
  return "f1";
}

void add_metric(ir::NoiseMetric m, Library& lib) {
  switch (m) {
    case ir::NoiseMetric::Euclidean:
      lib.add("ptl_metric_euclidean", R"(// cellular_noise.h metric_distance (squared) and metric_gradient, d(distance)/dp for the
// feature at offset v = feature - p, Euclidean.
float ptl_distance_euclidean(vec4 v, int dims) {
  float r = 0.0;
  for (int a = 0; a < dims; ++a) r += v[a] * v[a];
  return r;
}
vec4 ptl_distance_gradient_euclidean(vec4 v, float dist, int dims) {
  float inv = dist > 0.0 ? -1.0 / dist : 0.0;
  return v * inv;
}
)");
      return;
    case ir::NoiseMetric::Manhattan:
      lib.add("ptl_metric_manhattan", R"(// cellular_noise.h metric_distance and metric_gradient, Manhattan (v = feature - p).
float ptl_distance_manhattan(vec4 v, int dims) {
  float r = 0.0;
  for (int a = 0; a < dims; ++a) r += abs(v[a]);
  return r;
}
vec4 ptl_distance_gradient_manhattan(vec4 v, float dist, int dims) { return -sign(v); }
)");
      return;
    case ir::NoiseMetric::Chebyshev:
      lib.add("ptl_metric_chebyshev", R"(// cellular_noise.h metric_distance and metric_gradient, Chebyshev (v = feature - p): the
// gradient follows the first axis of largest |v|.
float ptl_distance_chebyshev(vec4 v, int dims) {
  float r = 0.0;
  for (int a = 0; a < dims; ++a) r = max(r, abs(v[a]));
  return r;
}
vec4 ptl_distance_gradient_chebyshev(vec4 v, float dist, int dims) {
  int arg = 0;
  for (int a = 1; a < dims; ++a) arg = abs(v[a]) > abs(v[arg]) ? a : arg;
  vec4 g = vec4(0.0);
  g[arg] = -sign(v[arg]);
  return g;
}
)");
      return;
  }
}

std::string add_cellular(int d, bool periodic, ir::NoiseCellReturn cell, ir::NoiseMetric metric,
                         std::uint32_t seed, Library& lib) {
  add_basis_struct(lib);
  add_split_for(periodic, lib);
  add_hash(seed, lib);
  for (int a = 0; a < d; ++a) add_feature_table(seed, a, lib);
  const bool id = cell == ir::NoiseCellReturn::CellId;
  if (id) add_value_table(seed, lib);
  add_metric(metric, lib);
  lib.add("ptl_CellSearch", R"(// cellular_noise.h CellSearch: the running search state of one point: the two smallest
// distances (squared for Euclidean), the offsets to their feature points, the nearest cell's hash.
struct ptl_CellSearch {
  float best1;
  float best2;
  vec4 v1;
  vec4 v2;
  int hash1;
};
)");
  if (periodic) {
    lib.add("ptl_wrap_cell", R"(// cellular_noise.h wrap_cell: the permutation index of the cell `offset` (-2..2) cells from c
// (in [0, period)), wrapped modulo the period first; adding 2 period keeps % non-negative.
int ptl_wrap_cell(int c, int offset, int period) { return ((c + offset + 2 * period) % period) & 255; }
)");
  }
  const std::string tag = dims_text(d) + "_" + metric_tag(metric) + periodic_tag(periodic);
  const std::string search = "ptl_cell_search" + tag + "_" + seed_tag(seed);
  std::string features = "vec4(";
  for (int a = 0; a < 4; ++a) {
    if (a) features += ", ";
    features += a < d ? "ptl_feature" + std::to_string(a) + "_" + seed_tag(seed) + "[h]" : "0.0";
  }
  features += ")";
  lib.add(search,
          fill(R"(// cellular_noise.h cellular_noise / visit_cell: visits the (2 radius + 1)^@D@ cells around p's cell
// c0 (fraction f), axis 0 fastest, over seed @SEED@'s feature points.
ptl_CellSearch @NAME@(ivec4 c0, vec4 f, ptl_Basis bp, int radius) {
  ptl_CellSearch s = ptl_CellSearch(3.0e38, 3.0e38, vec4(0.0), vec4(0.0), 0);
  int side = 2 * radius + 1;
  int cells = @CELLS@;
  for (int index = 0; index < cells; ++index) {
    ivec4 offset = ivec4(0);
    int rest = index;
    for (int a = 0; a < @D@; ++a) {
      offset[a] = rest % side - radius;
      rest /= side;
    }
    ivec4 c = ivec4(0);
    for (int a = 0; a < @D@; ++a) c[a] = @WRAP@;
    int h = ptl_hash_@S@(c, @D@);
    vec4 feature = @FEATURES@;
    vec4 v = vec4(0.0);
    for (int a = 0; a < @D@; ++a) {
      v[a] = (float(offset[a]) + 0.5) + bp.jitter * (feature[a] - 0.5) - f[a];
    }
    float dist = ptl_distance_@METRIC@(v, @D@);
    bool nearest = dist < s.best1;
    bool second = dist < s.best2;
    s.v2 = nearest ? s.v1 : (second ? v : s.v2);
    s.v1 = nearest ? v : s.v1;
    s.best2 = nearest ? s.best1 : (second ? dist : s.best2);
    s.best1 = nearest ? dist : s.best1;
    s.hash1 = nearest ? h : s.hash1;
  }
  return s;
}
)",
               {sub("NAME", search), sub("D", dims_text(d)), sub("SEED", std::to_string(seed)),
                sub("S", seed_tag(seed)),
                sub("CELLS", d == 1   ? "side"
                             : d == 2 ? "side * side"
                             : d == 3 ? "side * side * side"
                                      : "side * side * side * side"),
                sub("WRAP", periodic ? "ptl_wrap_cell(c0[a], offset[a], bp.period[a])"
                                     : "(c0[a] + offset[a]) & 255"),
                sub("FEATURES", features), sub("METRIC", metric_tag(metric))}));

  const std::string name = "ptl_cellular" + dims_text(d) + "_" + cell_tag(cell) + "_" +
                           metric_tag(metric) + periodic_tag(periodic) + "_" + seed_tag(seed);
  const bool euclidean = metric == ir::NoiseMetric::Euclidean;
  std::string value, gradient;
  switch (cell) {
    case ir::NoiseCellReturn::F1:
      value = "f1";
      gradient = "ptl_distance_gradient_@METRIC@(s.v1, f1, @D@)";
      break;
    case ir::NoiseCellReturn::F2:
      value = "f2";
      gradient = "ptl_distance_gradient_@METRIC@(s.v2, f2, @D@)";
      break;
    case ir::NoiseCellReturn::F2MinusF1:
      value = "f2 - f1";
      gradient = "ptl_distance_gradient_@METRIC@(s.v2, f2, @D@) - ptl_distance_gradient_@METRIC@(s.v1, f1, @D@)";
      break;
    case ir::NoiseCellReturn::CellId:
      value = "(ptl_value_@S@[s.hash1] + 1.0) * 0.5";
      gradient = "vec4(0.0)";
      break;
  }
  const bool needs_f2 = cell != ir::NoiseCellReturn::F1 && cell != ir::NoiseCellReturn::CellId;
  lib.add(name,
          fill(fill(R"(// cellular_noise.h cellular_noise_exact / finish_search (Worley 1996), @CELL@, @METRIC@: the 3^D
// search, repeated over 5^D cells when the wanted distance exceeds what 3^D provably covers
// (radius + 0.5 - jitter / 2 + the distance from p to its cell's nearest face).
float @NAME@(vec4 p, ptl_Basis bp, out vec4 grad) {
  ivec4 c0, c1, pc;
  vec4 f;
  @SPLIT@
  float face = 1.0;
  for (int a = 0; a < @D@; ++a) face = min(face, min(f[a], 1.0 - f[a]));
  float n = 0.0;
  grad = vec4(0.0);
  for (int radius = 1; radius <= 2; ++radius) {
    ptl_CellSearch s = @SEARCH@(pc, f, bp, radius);
    float f1 = @F1@;
    float f2 = @F2@;
    n = @VALUE@;
    grad = @GRADIENT@;
    float bound = float(radius) + 0.5 - 0.5 * bp.jitter + face;
    if (@NEEDED@ <= bound) break;
  }
  return n;
}
)",
                    {sub("VALUE", value), sub("GRADIENT", gradient)}),
               {sub("NAME", name), sub("CELL", cell_tag(cell)), sub("METRIC", metric_tag(metric)),
                sub("SPLIT", split_call(d, periodic)), sub("SEARCH", search), sub("D", dims_text(d)),
                sub("S", seed_tag(seed)), sub("F1", euclidean ? "sqrt(s.best1)" : "s.best1"),
                sub("F2", euclidean ? "sqrt(s.best2)" : "s.best2"),
                sub("NEEDED", needs_f2 ? "f2" : "f1")}));
  return name;
}

// ---------------------------------------------------------------------------------------------
// Fractal sums (fractal_step.h) and the site function (evaluate_point.h).

void add_octave_state(Library& lib) {
  lib.add("ptl_OctaveState", R"(// fractal_step.h OctaveState: a fractal sum's running state and its derivatives.
struct ptl_OctaveState {
  float sum;
  float weight;
  vec4 dsum;
  vec4 dweight;
};
)");
}

// octave_step for one fractal kind: n and g the octave's basis value and gradient at p freq,
// amp = gain^i, cw the octave's weight (1, or the fraction of a partial last octave).
std::string add_octave_step(ir::NoiseFractal kind, Library& lib) {
  add_octave_state(lib);
  switch (kind) {
    case ir::NoiseFractal::Fbm:
      lib.add("ptl_octave_fbm", R"(// fractal_step.h octave_step, fBm (Musgrave): sum += cw amp n.
void ptl_octave_fbm(float n, vec4 g, float amp, float freq, float cw, float offset, float ridge_gain,
                    inout ptl_OctaveState st) {
  float camp = cw * amp;
  st.sum += camp * n;
  st.dsum += camp * freq * g;
}
)");
      return "ptl_octave_fbm";
    case ir::NoiseFractal::Turbulence:
      lib.add("ptl_octave_turbulence", R"(// fractal_step.h octave_step, turbulence (Perlin): sum += cw amp |n|.
void ptl_octave_turbulence(float n, vec4 g, float amp, float freq, float cw, float offset,
                           float ridge_gain, inout ptl_OctaveState st) {
  float camp = cw * amp;
  st.sum += camp * abs(n);
  st.dsum += camp * freq * (sign(n) * g);
}
)");
      return "ptl_octave_turbulence";
    case ir::NoiseFractal::Ridged:
      lib.add("ptl_octave_ridged", R"(// fractal_step.h octave_step, ridged multifractal (Musgrave, Texturing and Modeling ch. 16):
// s = (offset - |n|)^2 weight; sum += cw amp s; weight = clamp(s ridge_gain, 0, 1).
void ptl_octave_ridged(float n, vec4 g, float amp, float freq, float cw, float offset,
                       float ridge_gain, inout ptl_OctaveState st) {
  float camp = cw * amp;
  float s0 = offset - abs(n);
  float s1 = s0 * s0;
  float s2 = s1 * st.weight;
  float w = s2 * ridge_gain;
  float sn = sign(n);
  bool inside = w > 0.0 && w < 1.0;
  vec4 ds0 = -sn * (freq * g);
  vec4 ds2 = (2.0 * s0 * ds0) * st.weight + s1 * st.dweight;
  st.dsum += camp * ds2;
  st.dweight = inside ? ridge_gain * ds2 : vec4(0.0);
  st.sum += camp * s2;
  st.weight = min(max(w, 0.0), 1.0);
}
)");
      return "ptl_octave_ridged";
    case ir::NoiseFractal::Hybrid:
      lib.add("ptl_octave_hybrid", R"(// fractal_step.h octave_step, hybrid multifractal (Musgrave):
// w = min(weight, 1); s = (n + offset) amp; sum += cw w s; weight = w s.
void ptl_octave_hybrid(float n, vec4 g, float amp, float freq, float cw, float offset,
                       float ridge_gain, inout ptl_OctaveState st) {
  bool capped = st.weight >= 1.0;
  float w = capped ? 1.0 : st.weight;
  float s = (n + offset) * amp;
  vec4 dw = capped ? vec4(0.0) : st.dweight;
  vec4 ds = amp * (freq * g);
  st.dsum += cw * (dw * s + w * ds);
  st.dweight = dw * s + w * ds;
  st.sum += cw * (w * s);
  st.weight = w * s;
}
)");
      return "ptl_octave_hybrid";
    case ir::NoiseFractal::None:
      break;
  }
  return {};
}

const char* basis_tag(ir::NoiseBasis b) {
  switch (b) {
    case ir::NoiseBasis::White: return "white";
    case ir::NoiseBasis::Value: return "value";
    case ir::NoiseBasis::ValueLinear: return "value_linear";
    case ir::NoiseBasis::Gradient: return "gradient";
    case ir::NoiseBasis::ValueGradient: return "value_gradient";
    case ir::NoiseBasis::Simplex: return "simplex";
    case ir::NoiseBasis::Cellular: return "cellular";
  }
  return "?";
}

const char* fractal_tag(ir::NoiseFractal f) {
  switch (f) {
    case ir::NoiseFractal::None: return "none";
    case ir::NoiseFractal::Fbm: return "fbm";
    case ir::NoiseFractal::Turbulence: return "turbulence";
    case ir::NoiseFractal::Ridged: return "ridged";
    case ir::NoiseFractal::Hybrid: return "hybrid";
  }
  return "?";
}

std::string add_site_basis(const ir::NoiseSite& site, std::uint32_t seed, Library& lib) {
  const int d = site.dims;
  const bool periodic = site.periodic;
  switch (site.basis) {
    case ir::NoiseBasis::White: return add_white(d, periodic, seed, lib);
    case ir::NoiseBasis::Value: return add_value(d, periodic, true, seed, lib);
    case ir::NoiseBasis::ValueLinear: return add_value(d, periodic, false, seed, lib);
    case ir::NoiseBasis::Gradient: return add_gradient(d, periodic, seed, lib);
    case ir::NoiseBasis::ValueGradient: return add_value_gradient(d, periodic, seed, lib);
    case ir::NoiseBasis::Simplex: return add_simplex_site_basis(d, periodic, seed, lib);
    case ir::NoiseBasis::Cellular:
      return add_cellular(d, periodic, site.cell, site.metric, seed, lib);
  }
  throw UserError("GLSL noise: unknown noise basis");
}

std::string vec_type(int d) { return d == 1 ? "float" : "vec" + dims_text(d); }
std::string ivec_type(int d) { return d == 1 ? "int" : "ivec" + dims_text(d); }
// `x` (VEC or IVEC of d components) widened to 4 components with zeros.
std::string widen(int d, const std::string& x, bool integer) {
  const char* zero = integer ? "0" : "0.0";
  const std::string type = integer ? "ivec4(" : "vec4(";
  std::string out = type + x;
  for (int a = d; a < 4; ++a) out += std::string(", ") + zero;
  return out + ")";
}
std::string narrow(int d, const std::string& x) {
  return d == 1 ? x + ".x" : d == 2 ? x + ".xy" : d == 3 ? x + ".xyz" : x;
}

void validate(const ir::NoiseSite& site) {
  if (site.dims < 1 || site.dims > 4) {
    throw UserError("GLSL noise: dims " + std::to_string(site.dims) + ": must be 1, 2, 3 or 4");
  }
  if (site.basis == ir::NoiseBasis::Simplex && site.dims < 2) {
    throw UserError("GLSL noise: simplex noise needs 2 to 4 dimensions");
  }
  if (site.basis == ir::NoiseBasis::Simplex && site.periodic && site.dims == 4) {
    throw UserError("GLSL noise: periodic (tileable) simplex noise is 2D or 3D only");
  }
}

}  // namespace

std::string add_noise_function(const ir::NoiseSite& site, std::uint32_t seed, Library& library) {
  validate(site);
  const int d = site.dims;
  const std::string name = std::string("ptl_noise_") + basis_tag(site.basis) +
                           (site.basis == ir::NoiseBasis::Cellular
                                ? std::string("_") + cell_tag(site.cell) + "_" + metric_tag(site.metric)
                                : std::string()) +
                           "_" + fractal_tag(site.fractal) + "_" + dims_text(d) + "d" +
                           periodic_tag(site.periodic) + "_" + seed_tag(seed);
  if (library.has(name)) return name;

  add_basis_struct(library);
  const std::string basis = add_site_basis(site, seed, library);

  // The fractal sum (evaluate_point.h fractal_point), when there is one.
  std::string unwarped;  // a call evaluating the basis or the fractal at q into gq
  if (site.fractal == ir::NoiseFractal::None) {
    unwarped = basis + "(q, base, gq)";
  } else {
    const std::string step = add_octave_step(site.fractal, library);
    if (site.periodic) add_octave_basis(library);
    const std::string fractal = name + "_fractal";
    library.add(
        fractal,
        fill(R"(// evaluate_point.h fractal_point with noise.cpp compile()'s octaves: octave i (whole ones,
// then a partial one weighted by the fraction) evaluates the basis at p lacunarity^i with
// amplitude gain^i, both accumulated in float (amp *= gain; freq *= lacunarity).@PNOTE@
float @NAME@(vec4 p, float octaves, float lacunarity, float gain, float offset, float ridge_gain,
             ptl_Basis base, ivec4 period, out vec4 grad) {
  int whole = int(floor(octaves));
  float partial = octaves - float(whole);
  int count = whole + (partial > 0.0 ? 1 : 0);
  float amp = 1.0;
  float freq = 1.0;
  int period_scale = 1;
  ptl_OctaveState st = ptl_OctaveState(0.0, 1.0, vec4(0.0), vec4(0.0));
  for (int i = 0; i < 32; ++i) {  // noise_impl.h kMaxOctaves
    if (i >= count) break;
    ptl_Basis bp = @OCTAVE_BASIS@;
    vec4 g;
    float n = @BASIS@(p * freq, bp, g);
    @STEP@(n, g, amp, freq, i < whole ? 1.0 : partial, offset, ridge_gain, st);
    amp *= gain;
    freq *= lacunarity;
    if (base.periodic) period_scale *= int(lacunarity);
  }
  grad = st.dsum;
  return st.sum;
}
)",
             {sub("NAME", fractal), sub("BASIS", basis), sub("STEP", step),
              sub("OCTAVE_BASIS", site.periodic ? "ptl_octave_basis(base, period, period_scale, " +
                                                      dims_text(d) + ")"
                                                : "base"),
              sub("PNOTE", site.periodic ? "\n// A tileable sum's periods grow by the (integer) "
                                           "lacunarity per octave."
                                         : "")}));
    unwarped = fractal + "(q, octaves, lacunarity, gain, offset, ridge_gain, base, period4, gq)";
  }

  // The domain warp's gradient noises, one seed per axis.
  std::string warp_lines;
  for (int a = 0; a < d; ++a) {
    const std::uint32_t ws = warp_seed(seed, a);
    const std::string wn = add_gradient(d, site.periodic, ws, library);
    const char axis = "xyzw"[a];
    warp_lines += std::string("    q.") + axis + " = p4." + axis + " + warp_amplitude * " + wn +
                  "(wp, wb, warp_grad[" + std::to_string(a) + "]);  // seed warp_seed(" +
                  std::to_string(seed) + ", " + std::to_string(a) + ")\n";
  }
  if (site.periodic) {
    library.add("ptl_warp_period", R"(// noise.cpp compile(): a tileable warp's period on each periodic axis is
// lround(period * |warp frequency|), an integer (the CPU validates that).
ivec4 ptl_warp_period(ivec4 period, float frequency, int dims) {
  ivec4 w = ivec4(0);
  for (int a = 0; a < dims; ++a) {
    if (period[a] > 0) w[a] = int(floor(float(period[a]) * abs(frequency) + 0.5));
  }
  return w;
}
)");
  }

  std::string description = std::string(basis_tag(site.basis)) + " noise";
  if (site.basis == ir::NoiseBasis::Cellular) {
    description += std::string(" (") + cell_tag(site.cell) + ", " + metric_tag(site.metric) + ")";
  }
  description += std::string(", fractal ") + fractal_tag(site.fractal) + ", " + dims_text(d) + "D" +
                 (site.periodic ? ", tileable" : "") + ", lattice seed " + std::to_string(seed);
  library.add(
      name,
      fill(R"(// A PTL noise site: @DESCRIPTION@ (noise/detail/evaluate_point.h evaluate_point).
// The domain warp (when warp_amplitude != 0) moves p to q = p + A w(p F), w a vector of gradient
// noises over the seeds warp_seed(seed, axis); by the chain rule
// grad_b = g_b + sum_a g_a (A F dw_a/dx_b), g the gradient at q.
float @NAME@(@VEC@ p, float octaves, float lacunarity, float gain, float offset, float ridge_gain,
             float gradient_weight, float jitter, float warp_amplitude, float warp_frequency,
             @IVEC@ period, out @VEC@ grad) {
  vec4 p4 = @P4@;
  ivec4 period4 = @PERIOD4@;
  ptl_Basis base = ptl_make_basis(@D@, period4, gradient_weight, jitter);
  bool warped = warp_amplitude != 0.0;
  vec4 q = p4;
  mat4 warp_grad = mat4(0.0);
  if (warped) {
    ptl_Basis wb = ptl_make_basis(@D@, @WARP_PERIOD@, 0.5, 1.0);
    vec4 wp = p4 * warp_frequency;
@WARP_LINES@  }
  vec4 gq;
  float n = @UNWARPED@;
  vec4 g = gq;
  if (warped) {
    float af = warp_amplitude * warp_frequency;
    for (int b = 0; b < @D@; ++b) {
      float s = gq[b];
      for (int a = 0; a < @D@; ++a) s += gq[a] * (af * warp_grad[a][b]);
      g[b] = s;
    }
  }
  grad = @GRAD@;
  return n;
}
)",
           {sub("DESCRIPTION", description), sub("NAME", name), sub("VEC", vec_type(d)),
            sub("IVEC", ivec_type(d)), sub("P4", widen(d, "p", false)),
            sub("PERIOD4", site.periodic ? widen(d, "period", true) : "ivec4(0)"),
            sub("WARP_PERIOD",
                site.periodic ? "ptl_warp_period(period4, warp_frequency, " + dims_text(d) + ")"
                              : "ivec4(0)"),
            sub("WARP_LINES", warp_lines), sub("UNWARPED", unwarped), sub("GRAD", narrow(d, "g")),
            sub("D", dims_text(d))}));
  return name;
}

}  // namespace proctex::glsl
