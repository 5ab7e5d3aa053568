#include "proctex/glsl/detail/vm_helpers.h"

namespace proctex::glsl::detail {

namespace {

// Each helper: its name, its GLSL text, and the helper it calls (or null).
struct Helper {
  ir::Op op;
  const char* name;
  const char* text;
  const char* needs[2];
};

// Integer ops work on uint to get the VM's wrapping two's complement without GLSL's undefined
// cases (negative operands of / and %, overflow of abs).
constexpr Helper kHelpers[] = {
    {ir::Op::IDiv, "ptl_idiv",
     "int ptl_idiv(int a, int b) {\n"
     "  if (b == 0) return 0;\n"
     "  uint q = uint(a < 0 ? -a : a) / uint(b < 0 ? -b : b);\n"
     "  return (a < 0) != (b < 0) ? -int(q) : int(q);\n"
     "}\n",
     {}},
    {ir::Op::IMod, "ptl_imod",  // C's remainder: the sign of the dividend
     "int ptl_imod(int a, int b) {\n"
     "  if (b == 0 || b == -1) return 0;\n"
     "  uint r = uint(a < 0 ? -a : a) % uint(b < 0 ? -b : b);\n"
     "  return a < 0 ? -int(r) : int(r);\n"
     "}\n",
     {}},
    {ir::Op::IAbs, "ptl_iabs", "int ptl_iabs(int a) { return a < 0 ? -a : a; }\n", {}},
    {ir::Op::FToI, "ptl_ftoi",  // NaN gives 0, out-of-range values saturate
     "int ptl_ftoi(float a) {\n"
     "  if (isnan(a)) return 0;\n"
     "  if (a >= 2147483648.0) return 2147483647;\n"
     "  if (a <= -2147483648.0) return -2147483647 - 1;\n"
     "  return int(a);\n"
     "}\n",
     {}},
    {ir::Op::Round, "ptl_round",  // half away from zero, as std::round; GLSL's round may not be
     "float ptl_round(float a) {\n"
     "  float t = trunc(a);\n"
     "  return abs(a - t) >= 0.5 ? t + sign(a) : t;\n"
     "}\n",
     {}},
    {ir::Op::Pow, "ptl_pow",  // std::pow: negative bases with whole exponents are defined
     "float ptl_pow(float a, float b) {\n"
     "  if (a >= 0.0) return a == 0.0 ? (b > 0.0 ? 0.0 : (b == 0.0 ? 1.0 : intBitsToFloat(0x7f800000))) : pow(a, b);\n"
     "  if (b != floor(b)) return intBitsToFloat(0x7fc00000);\n"
     "  float m = pow(-a, b);\n"
     "  return mod(b, 2.0) == 1.0 ? -m : m;\n"
     "}\n",
     {}},
    {ir::Op::Smoothstep, "ptl_smoothstep",  // GLSL leaves e0 >= e1 undefined
     "float ptl_smoothstep(float e0, float e1, float x) {\n"
     "  float t = min(max((x - e0) / (e1 - e0), 0.0), 1.0);\n"
     "  return t * t * (3.0 - 2.0 * t);\n"
     "}\n",
     {}},
    {ir::Op::Clamp, "ptl_clamp",  // GLSL leaves lo > hi undefined
     "float ptl_clamp(float x, float lo, float hi) { return min(max(x, lo), hi); }\n", {}},
    {ir::Op::Step, "ptl_step", "float ptl_step(float edge, float x) { return x < edge ? 0.0 : 1.0; }\n",
     {}},
    // The texture building blocks, as noise/building_blocks.h writes them.
    {ir::Op::Pulse, "ptl_pulse",
     "float ptl_pulse(float a, float b, float x) { return ptl_step(a, x) - ptl_step(b, x); }\n",
     {"ptl_step"}},
    {ir::Op::Boxstep, "ptl_boxstep",
     "float ptl_boxstep(float a, float b, float x) { return ptl_clamp((x - a) / (b - a), 0.0, 1.0); }\n",
     {"ptl_clamp"}},
    {ir::Op::Bias, "ptl_bias",
     "float ptl_bias(float b, float x) { return ptl_pow(x, log(b) / log(0.5)); }\n", {"ptl_pow"}},
    {ir::Op::Gain, "ptl_gain",
     "float ptl_gain(float g, float x) {\n"
     "  return x < 0.5 ? ptl_bias(1.0 - g, 2.0 * x) * 0.5\n"
     "                 : 1.0 - ptl_bias(1.0 - g, 2.0 - 2.0 * x) * 0.5;\n"
     "}\n",
     {"ptl_bias"}},
    {ir::Op::GammaCorrect, "ptl_gammacorrect",
     "float ptl_gammacorrect(float gamma, float x) { return ptl_pow(x, 1.0 / gamma); }\n", {"ptl_pow"}},
    {ir::Op::FilteredStep, "ptl_filteredstep",
     "float ptl_filteredstep(float edge, float x, float w) {\n"
     "  if (!(w > 0.0)) return ptl_step(edge, x);\n"
     "  return ptl_clamp((x - edge) / w + 0.5, 0.0, 1.0);\n"
     "}\n",
     {"ptl_clamp", "ptl_step"}},
    {ir::Op::FilteredPulse, "ptl_filteredpulse",
     "float ptl_filteredpulse(float a, float b, float x, float w) {\n"
     "  if (!(w > 0.0)) return ptl_pulse(a, b, x);\n"
     "  float x0 = x - 0.5 * w, x1 = x + 0.5 * w;\n"
     "  return max(0.0, min(x1, b) - max(x0, a)) / w;\n"
     "}\n",
     {"ptl_pulse"}},
};

const Helper* find_helper(ir::Op op) {
  for (const Helper& h : kHelpers)
    if (h.op == op) return &h;
  return nullptr;
}

const Helper* find_helper(const char* name) {
  for (const Helper& h : kHelpers)
    if (std::string(h.name) == name) return &h;
  return nullptr;
}

void add_helper(const Helper& helper, Library& library) {
  if (library.has(helper.name)) return;
  for (const char* needed : helper.needs)
    if (needed) add_helper(*find_helper(needed), library);
  library.add(helper.name, helper.text);
}

}  // namespace

std::string vm_helper(ir::Op op, Library& library) {
  const Helper* helper = find_helper(op);
  if (!helper) return {};
  add_helper(*helper, library);
  return helper->name;
}

void add_spline_helpers(Library& library) {
  library.add("ptl_catmull_rom",
              "// Catmull-Rom through k1 (t = 0) and k2 (t = 1), as noise/spline.cpp.\n"
              "float ptl_catmull_rom(float t, float k0, float k1, float k2, float k3) {\n"
              "  float c3 = -0.5 * k0 + 1.5 * k1 - 1.5 * k2 + 0.5 * k3;\n"
              "  float c2 = k0 - 2.5 * k1 + 2.0 * k2 - 0.5 * k3;\n"
              "  float c1 = -0.5 * k0 + 0.5 * k2;\n"
              "  return ((c3 * t + c2) * t + c1) * t + k1;\n"
              "}\n");
  library.add("ptl_spline_span",
              "// The span of x in [0, 1] over `knots` knots (NaN: the first), and t within it.\n"
              "int ptl_spline_span(float x, int knots, out float t) {\n"
              "  int spans = knots - 3;\n"
              "  float u = (x >= 0.0 ? min(x, 1.0) : 0.0) * float(spans);\n"
              "  int span = min(int(u), spans - 1);\n"
              "  t = u - float(span);\n"
              "  return span;\n"
              "}\n");
}

}  // namespace proctex::glsl::detail
