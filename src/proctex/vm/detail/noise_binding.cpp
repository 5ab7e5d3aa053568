#include "proctex/vm/detail/noise_binding.h"

#include <bit>

#include "proctex/noise/spline.h"

namespace proctex::vm::detail {
namespace {

noise::Basis basis(ir::NoiseBasis b) {
  switch (b) {
    case ir::NoiseBasis::White: return noise::Basis::White;
    case ir::NoiseBasis::Value: return noise::Basis::Value;
    case ir::NoiseBasis::ValueLinear: return noise::Basis::ValueLinear;
    case ir::NoiseBasis::Gradient: return noise::Basis::Gradient;
    case ir::NoiseBasis::ValueGradient: return noise::Basis::ValueGradient;
    case ir::NoiseBasis::Simplex: return noise::Basis::Simplex;
    case ir::NoiseBasis::Cellular: return noise::Basis::Cellular;
  }
  return noise::Basis::Gradient;
}

noise::Fractal fractal(ir::NoiseFractal f) {
  switch (f) {
    case ir::NoiseFractal::None: return noise::Fractal::None;
    case ir::NoiseFractal::Fbm: return noise::Fractal::Fbm;
    case ir::NoiseFractal::Turbulence: return noise::Fractal::Turbulence;
    case ir::NoiseFractal::Ridged: return noise::Fractal::Ridged;
    case ir::NoiseFractal::Hybrid: return noise::Fractal::Hybrid;
  }
  return noise::Fractal::None;
}

noise::CellReturn cell_return(ir::NoiseCellReturn c) {
  switch (c) {
    case ir::NoiseCellReturn::F1: return noise::CellReturn::F1;
    case ir::NoiseCellReturn::F2: return noise::CellReturn::F2;
    case ir::NoiseCellReturn::F2MinusF1: return noise::CellReturn::F2MinusF1;
    case ir::NoiseCellReturn::CellId: return noise::CellReturn::CellId;
  }
  return noise::CellReturn::F1;
}

noise::Metric metric(ir::NoiseMetric m) {
  switch (m) {
    case ir::NoiseMetric::Euclidean: return noise::Metric::Euclidean;
    case ir::NoiseMetric::Manhattan: return noise::Metric::Manhattan;
    case ir::NoiseMetric::Chebyshev: return noise::Metric::Chebyshev;
  }
  return noise::Metric::Euclidean;
}

}  // namespace

NoiseConfigBits noise_config(const ir::NoiseSite& site, const std::uint32_t* src) {
  NoiseConfigBits config;
  const std::size_t count = site.source_count() - site.dims;
  for (std::size_t i = 0; i < count; ++i) config.bits[i] = src[site.dims + i];
  return config;
}

noise::NoiseSpec noise_spec(const ir::NoiseSite& site, const NoiseConfigBits& config) {
  auto value = [&](ir::NoiseConfig c) {
    return std::bit_cast<float>(config.bits[static_cast<std::size_t>(c)]);
  };
  noise::NoiseSpec spec;
  spec.basis.basis = basis(site.basis);
  spec.basis.seed = config.bits[static_cast<std::size_t>(ir::NoiseConfig::Seed)];
  spec.basis.cell = cell_return(site.cell);
  spec.basis.metric = metric(site.metric);
  spec.basis.gradient_weight = value(ir::NoiseConfig::GradientWeight);
  spec.basis.jitter = value(ir::NoiseConfig::Jitter);
  if (site.periodic) {
    for (int a = 0; a < site.dims; ++a) {
      spec.basis.period[a] = std::bit_cast<std::int32_t>(config.bits[ir::kNoiseConfigCount + a]);
    }
  }
  spec.fractal.kind = fractal(site.fractal);
  spec.fractal.octaves = value(ir::NoiseConfig::Octaves);
  spec.fractal.lacunarity = value(ir::NoiseConfig::Lacunarity);
  spec.fractal.gain = value(ir::NoiseConfig::Gain);
  spec.fractal.offset = value(ir::NoiseConfig::Offset);
  spec.fractal.ridge_gain = value(ir::NoiseConfig::RidgeGain);
  spec.warp.amplitude = value(ir::NoiseConfig::WarpAmplitude);
  spec.warp.frequency = value(ir::NoiseConfig::WarpFrequency);
  return spec;
}

const noise::Noise& NoiseCache::get(std::uint32_t slot, const ir::NoiseSite& site,
                                    const NoiseConfigBits& config) {
  Entry& entry = entries_[slot];
  if (!entry.noise || !(entry.config == config)) {
    entry.noise.reset();
    entry.noise.emplace(noise_spec(site, config), site.dims);  // may throw UserError
    entry.config = config;
  }
  return *entry.noise;
}

void noise_point(const noise::Noise& noise, const ir::NoiseSite& site, const std::uint32_t* src,
                 std::uint32_t* dst) {
  float p[4], out[5];
  for (int a = 0; a < site.dims; ++a) p[a] = std::bit_cast<float>(src[a]);
  out[0] = noise.evaluate(p, site.gradient ? out + 1 : nullptr);
  for (std::size_t i = 0; i < site.destination_count(); ++i)
    dst[i] = std::bit_cast<std::uint32_t>(out[i]);
}

void spline_point(std::uint32_t k, const std::uint32_t* src, std::size_t count,
                  std::uint32_t* dst, std::vector<float>& knots) {
  const float t = std::bit_cast<float>(src[0]);
  const std::size_t knot_count = (count - 1) / k;
  float values[4];
  for (std::uint32_t c = 0; c < k; ++c) {
    gather_knots(k, c, src + 1, knot_count, knots);
    values[c] = noise::spline(t, knots);
  }
  for (std::uint32_t c = 0; c < k; ++c) dst[c] = std::bit_cast<std::uint32_t>(values[c]);
}

}  // namespace proctex::vm::detail
