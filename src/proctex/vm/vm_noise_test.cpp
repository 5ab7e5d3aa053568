// The noise and spline instructions: values from the noise library, config from uniform (or
// varying) operands, the per-executor cache, impossible specs, periodic noise, gradients, and
// both executors and evaluate_constant agreeing.
#include <gtest/gtest.h>

#include "proctex/base/error.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/spline.h"
#include "proctex/vm/vm_test_util.h"

namespace proctex::vm::test {
namespace {

// Config operands with the NoiseSpec defaults; octaves from `octaves` when given.
std::vector<Reg> config(Builder& b, Reg seed, std::optional<Reg> octaves = std::nullopt) {
  const noise::NoiseSpec d;
  std::vector<Reg> regs = {seed, octaves ? *octaves : b.constant(d.fractal.octaves),
                           b.constant(d.fractal.lacunarity), b.constant(d.fractal.gain),
                           b.constant(d.fractal.offset), b.constant(d.fractal.ridge_gain),
                           b.constant(d.basis.gradient_weight), b.constant(d.basis.jitter),
                           b.constant(d.warp.amplitude), b.constant(d.warp.frequency)};
  return regs;
}

// dst = noise(coords, config...): the value and, with a gradient site, the partials.
std::vector<Reg> emit_noise(Builder& b, ir::NoiseSite site, std::vector<Reg> coords,
                            std::vector<Reg> config_regs, std::vector<Reg> periods = {}) {
  b.p.noise_sites.push_back(site);
  std::vector<Reg> src = coords;
  src.insert(src.end(), config_regs.begin(), config_regs.end());
  src.insert(src.end(), periods.begin(), periods.end());
  std::vector<Reg> dst;
  for (std::size_t i = 0; i < site.destination_count(); ++i) dst.push_back(b.reg());
  b.p.emit(Op::Noise, dst, src, static_cast<std::uint32_t>(b.p.noise_sites.size() - 1));
  return dst;
}

TEST(VmNoise, GradientNoiseReferenceValue) {
  for (bool uniform_coords : {false, true}) {
    Builder b;
    std::vector<Reg> p;
    for (int c = 0; c < 3; ++c) p.push_back(b.input("P", c));
    if (uniform_coords) p = {b.constant(3.14f), b.constant(42.0f), b.constant(7.0f)};
    const Reg v = emit_noise(b, ir::NoiseSite{}, p, config(b, b.constant_int(0)))[0];
    b.color({v, v, v});
    const Executable exe(b.uniform_marked());
    EXPECT_EQ(exe.uniform(v), uniform_coords);
    const ParameterValues params(exe);
    Inputs in(5);
    for (int c = 0; c < 3; ++c) in.P[c].assign(5, c == 0 ? 3.14f : c == 1 ? 42.0f : 7.0f);
    const Outputs out = run_both(exe, params, in, 5);
    EXPECT_NEAR(out.color[0][2], 0.13692005f, 1e-7f);
    EXPECT_EQ(bits(out.color[0][2]), bits(noise::perlin_noise(3.14f, 42.0f, 7.0f)));
  }
}

// fBm with its gradient, octaves from a parameter: equal to the library's own evaluation, and
// a new parameter value rebuilds the cached noise.
TEST(VmNoise, FractalWithGradientFollowsItsParameters) {
  Builder b;
  std::vector<Reg> p;
  for (int c = 0; c < 3; ++c) p.push_back(b.input("P", c));
  const Reg octaves = b.param("octaves", 4.0f);
  const Reg seed = b.param_int("seed", 7);
  ir::NoiseSite site;
  site.fractal = ir::NoiseFractal::Fbm;
  site.gradient = true;
  const std::vector<Reg> out_regs = emit_noise(b, site, p, config(b, seed, octaves));
  b.color({out_regs[0], out_regs[1], out_regs[2], out_regs[3]});
  const Executable exe(b.uniform_marked());
  ParameterValues params(exe);
  Inputs in(300, 4, -20.0f, 20.0f);
  BatchExecutor batched(exe, params);
  for (double oct : {4.0, 2.5, 4.0}) {
    params.set("octaves", {oct});
    const Outputs out = run_both(exe, params, in, 300);
    Outputs again(300);
    batched.run(in.batch(300), again.batch());  // one executor, its cache across values
    expect_same_bits(again, out, "cached");
    noise::NoiseSpec spec;
    spec.basis.seed = 7;
    spec.fractal.kind = noise::Fractal::Fbm;
    spec.fractal.octaves = static_cast<float>(oct);
    const noise::Noise reference(spec, 3);
    for (std::size_t i = 0; i < 300; i += 13) {
      const float point[3] = {in.P[0][i], in.P[1][i], in.P[2][i]};
      float gradient[3];
      EXPECT_EQ(bits(out.color[0][i]), bits(reference.evaluate(point, gradient)));
      EXPECT_EQ(bits(out.color[1][i]), bits(gradient[0]));
      EXPECT_EQ(bits(out.color[3][i]), bits(gradient[2]));
    }
  }
}

TEST(VmNoise, ImpossibleSpecIsAUserError) {
  Builder b;
  std::vector<Reg> p = {b.input("P", 0), b.input("P", 1)};
  ir::NoiseSite site;
  site.dims = 2;
  site.fractal = ir::NoiseFractal::Fbm;
  const Reg octaves = b.param("octaves", 40.0f);
  const Reg v = emit_noise(b, site, p, config(b, b.constant_int(0), octaves))[0];
  b.color({v, v, v});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  Inputs in(10);
  EXPECT_THROW((run_with<BatchExecutor>(exe, params, in, 10)), UserError);
  EXPECT_THROW((run_with<ScalarExecutor>(exe, params, in, 10)), UserError);
  // The constant folder leaves it for run time.
  const ir::Instruction& call = exe.program().code.back();
  std::vector<std::uint32_t> src(call.src.size()), dst(call.dst.size());
  const noise::NoiseSpec d;
  const float values[] = {40.0f, d.fractal.lacunarity, d.fractal.gain, d.fractal.offset,
                          d.fractal.ridge_gain, d.basis.gradient_weight, d.basis.jitter,
                          d.warp.amplitude, d.warp.frequency};
  for (std::size_t i = 0; i < 9; ++i) src[3 + i] = bits(values[i]);
  EXPECT_FALSE(evaluate_constant(exe.program(), call, src, dst));
  src[3] = bits(3.0f);
  EXPECT_TRUE(evaluate_constant(exe.program(), call, src, dst));
}

TEST(VmNoise, PeriodicCellularNoise) {
  Builder b;
  const Reg x = b.input("P", 0), y = b.input("P", 1);
  ir::NoiseSite site;
  site.basis = ir::NoiseBasis::Cellular;
  site.cell = ir::NoiseCellReturn::F2MinusF1;
  site.metric = ir::NoiseMetric::Manhattan;
  site.dims = 2;
  site.periodic = true;
  const std::vector<Reg> periods = {b.constant_int(4), b.constant_int(6)};
  const Reg v = emit_noise(b, site, {x, y}, config(b, b.constant_int(3)), periods)[0];
  // The same noise one period along x.
  const Reg x4 = b.op(Op::FAdd, {x, b.constant(4.0f)});
  const Reg w = emit_noise(b, site, {x4, y}, config(b, b.constant_int(3)), periods)[0];
  b.color({v, w, v});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  Inputs in(200, 8, 0.0f, 3.0f);
  const Outputs out = run_both(exe, params, in, 200);
  for (std::size_t i = 0; i < 200; ++i) EXPECT_NEAR(out.color[0][i], out.color[1][i], 1e-5f);
}

// Config operands that vary per lane (an unmarked program): one noise per run of equal config.
TEST(VmNoise, VaryingConfig) {
  Builder b;
  std::vector<Reg> p;
  for (int c = 0; c < 3; ++c) p.push_back(b.input("P", c));
  const Reg positive = b.op(Op::FGt, {p[0], b.constant(0.0f)});
  const Reg seed = b.op(Op::BToI, {positive});
  ir::NoiseSite site;
  site.basis = ir::NoiseBasis::Value;
  const Reg v = emit_noise(b, site, p, config(b, seed))[0];
  b.color({v, v, v});
  const Executable exe(b.p);  // unmarked: everything varying
  const ParameterValues params(exe);
  Inputs in(300);
  const Outputs out = run_both(exe, params, in, 300);
  for (std::uint32_t s : {0u, 1u}) {
    noise::NoiseSpec spec;
    spec.basis.basis = noise::Basis::Value;
    spec.basis.seed = s;
    const noise::Noise reference(spec, 3);
    for (std::size_t i = 0; i < 300; ++i) {
      if ((in.P[0][i] > 0.0f) != (s == 1)) continue;
      const float point[3] = {in.P[0][i], in.P[1][i], in.P[2][i]};
      EXPECT_EQ(bits(out.color[0][i]), bits(reference.evaluate(point)));
    }
  }
}

// A destination that is also a coordinate, and batch-size independence.
TEST(VmNoise, DestinationMayBeACoordinate) {
  Builder b;
  const Reg x = b.input("P", 0), y = b.input("P", 1);
  ir::NoiseSite site;
  site.dims = 2;
  site.basis = ir::NoiseBasis::Simplex;
  site.gradient = true;
  b.p.noise_sites.push_back(site);
  std::vector<Reg> src = {x, y};
  for (Reg r : config(b, b.constant_int(2))) src.push_back(r);
  b.p.emit(Op::Noise, {y, x, b.reg()}, src, 0);
  b.color({x, y, x});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  Inputs in(1000);
  const Outputs all = run_both(exe, params, in, 1000);
  noise::NoiseSpec spec;
  spec.basis.basis = noise::Basis::Simplex;
  spec.basis.seed = 2;
  const noise::Noise reference(spec, 2);
  for (std::size_t i = 0; i < 1000; i += 7) {
    const float point[2] = {in.P[0][i], in.P[1][i]};
    float gradient[2];
    const float value = reference.evaluate(point, gradient);
    EXPECT_EQ(bits(all.color[1][i]), bits(value));
    EXPECT_EQ(bits(all.color[0][i]), bits(gradient[0]));
  }
  for (std::size_t size : {1, 3, 4, 255, 256, 257}) {
    const Outputs part = run_both(exe, params, in, size);
    for (std::size_t i = 0; i < size; ++i) ASSERT_EQ(bits(part.color[1][i]), bits(all.color[1][i]));
  }
}

// spline(t, knots...) with k components per knot.
std::vector<Reg> emit_spline(Builder& b, std::uint32_t k, Reg t, const std::vector<Reg>& knots) {
  std::vector<Reg> src = {t};
  src.insert(src.end(), knots.begin(), knots.end());
  std::vector<Reg> dst;
  for (std::uint32_t c = 0; c < k; ++c) dst.push_back(b.reg());
  b.p.emit(Op::Spline, dst, src, k);
  return dst;
}

TEST(VmNoise, SplineThroughLinearKnotsIsLinear) {
  Builder b;
  const Reg t = b.input("uv", 0);
  std::vector<Reg> knots;
  for (float v : {0.0f, 1.0f, 2.0f, 3.0f}) knots.push_back(b.constant(v));
  const Reg s = emit_spline(b, 1, t, knots)[0];
  b.color({s, s, s});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  Inputs in(5);
  in.uv[0] = {0.0f, 0.25f, 0.5f, 1.0f, 2.0f};
  const Outputs out = run_both(exe, params, in, 5);
  EXPECT_EQ(out.color[0][0], 1.0f);
  EXPECT_EQ(out.color[0][1], 1.25f);
  EXPECT_EQ(out.color[0][2], 1.5f);
  EXPECT_EQ(out.color[0][3], 2.0f);
  EXPECT_EQ(out.color[0][4], 2.0f);  // t clamped to [0, 1]
}

TEST(VmNoise, SplinesOfColoursWithUniformAndVaryingKnots) {
  for (std::uint32_t k : {1u, 3u, 4u}) {
    for (bool varying_knots : {false, true}) {
      Builder b;
      const Reg t = b.input("uv", 0);
      const Reg px = b.input("P", 0);
      std::vector<Reg> knots;
      std::vector<float> values;
      for (std::uint32_t j = 0; j < 6 * k; ++j) {
        values.push_back(std::sin(static_cast<float>(j) * 1.7f));
        knots.push_back(b.constant(values.back()));
      }
      if (varying_knots) knots[k + 1 < knots.size() ? k + 1 : 0] = px;
      // t is also the first destination: the spline must read it before writing.
      std::vector<Reg> src = {t};
      src.insert(src.end(), knots.begin(), knots.end());
      std::vector<Reg> dst = {t};
      for (std::uint32_t c = 1; c < k; ++c) dst.push_back(b.reg());
      b.p.emit(Op::Spline, dst, src, k);
      b.color({dst[0], dst[k > 1 ? 1 : 0], dst[k > 2 ? 2 : 0], dst[k - 1]});
      const Executable exe(b.uniform_marked());
      const ParameterValues params(exe);
      Inputs in(300, 2, -0.2f, 1.2f);
      SCOPED_TRACE("k " + std::to_string(k) + (varying_knots ? " varying" : " uniform"));
      const Outputs out = run_both(exe, params, in, 300);
      for (std::size_t i = 0; i < 300; i += 11) {
        std::vector<float> lane_values = values;
        if (varying_knots) lane_values[k + 1] = in.P[0][i];
        for (std::uint32_t c = 0; c < k && c < 4; ++c) {
          std::vector<float> component;
          for (std::size_t j = 0; j < 6; ++j) component.push_back(lane_values[j * k + c]);
          const float expected = noise::spline(in.uv[0][i], component);
          const float got = c == 0 ? out.color[0][i] : c == k - 1 ? out.color[3][i]
                                                                 : out.color[c][i];
          EXPECT_EQ(bits(got), bits(expected)) << "lane " << i << " component " << c;
        }
      }
      // The constant folder agrees.
      const ir::Instruction& call = exe.program().code.back();
      std::vector<std::uint32_t> src_bits = {bits(0.3f)};
      for (std::size_t j = 0; j < values.size(); ++j) src_bits.push_back(bits(values[j]));
      std::vector<std::uint32_t> dst_bits(k);
      ASSERT_TRUE(evaluate_constant(exe.program(), call, src_bits, dst_bits));
      std::vector<float> component;
      for (std::size_t j = 0; j < 6; ++j) component.push_back(values[j * k]);
      EXPECT_EQ(dst_bits[0], bits(noise::spline(0.3f, component)));
    }
  }
}

TEST(VmNoise, EvaluateConstantMatchesTheExecutors) {
  Builder b;
  const std::vector<Reg> p = {b.constant(1.5f), b.constant(-2.25f), b.constant(0.125f),
                              b.constant(9.0f)};
  ir::NoiseSite site;
  site.dims = 4;
  site.basis = ir::NoiseBasis::ValueGradient;
  site.fractal = ir::NoiseFractal::Ridged;
  site.gradient = true;
  const std::vector<Reg> out_regs = emit_noise(b, site, p, config(b, b.constant_int(11)));
  b.color({out_regs[0], out_regs[1], out_regs[4]});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  Inputs in(4);
  const Outputs out = run_both(exe, params, in, 4);
  const ir::Instruction& call = exe.program().code.back();
  std::vector<std::uint32_t> src;
  const noise::NoiseSpec d;
  for (float v : {1.5f, -2.25f, 0.125f, 9.0f}) src.push_back(bits(v));
  src.push_back(11u);
  for (float v : {d.fractal.octaves, d.fractal.lacunarity, d.fractal.gain, d.fractal.offset,
                  d.fractal.ridge_gain, d.basis.gradient_weight, d.basis.jitter,
                  d.warp.amplitude, d.warp.frequency})
    src.push_back(bits(v));
  std::vector<std::uint32_t> dst(5);
  ASSERT_TRUE(evaluate_constant(exe.program(), call, src, dst));
  EXPECT_EQ(dst[0], bits(out.color[0][3]));
  EXPECT_EQ(dst[1], bits(out.color[1][3]));
  EXPECT_EQ(dst[4], bits(out.color[2][3]));
}

}  // namespace
}  // namespace proctex::vm::test
