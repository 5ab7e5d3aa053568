// proctex noise: images, plots, statistics and point values of every noise and fractal.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.h"
#include "cli/noise_options.h"
#include "cli/output_options.h"
#include "cli/point_file.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/image/plot.h"
#include "proctex/image/spectrum.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/sampling.h"

namespace proctex::cli {
namespace {

struct NoiseArgs {
  std::string type = "gradient", cell = "f1", metric = "euclidean", fractal = "none";
  float octaves = 6.0f, lacunarity = noise::kDefaultLacunarity, gain = 0.5f, roughness = 0.0f;
  float offset_param = 1.0f, ridge_gain = 2.0f, jitter = 1.0f, weight = 0.5f;
  float frequency = 8.0f, z = 0.0f, w = 0.0f;
  std::uint32_t seed = 0;
  int dims = 2;
  std::string offset = "0,0", size = "256x256", warp, output, points, compression;
  bool tileable = false, gradient = false, stats = false;
  int threads = 0;
  CLI::Option* gain_option = nullptr;
  CLI::Option* roughness_option = nullptr;
  CLI::Option* dims_option = nullptr;
  CLI::Option* lacunarity_option = nullptr;
};

template <class T>
T require(std::optional<T> value, const std::string& option, const std::string& text,
          const std::string& choices) {
  if (!value) throw UserError(option + " '" + text + "': unknown; choose one of " + choices);
  return *value;
}

noise::NoiseSpec build_spec(const NoiseArgs& a, int dims, const Size& size) {
  if (!(a.frequency > 0.0f) || !std::isfinite(a.frequency)) {
    throw UserError("--frequency " + std::to_string(a.frequency) + ": must be a positive number");
  }
  if (!std::isfinite(a.z) || !std::isfinite(a.w)) throw UserError("--z and --w must be finite");
  noise::NoiseSpec spec;
  spec.basis.basis = require(noise::parse_basis(a.type), "--type", a.type,
                             "white, value, value-linear, gradient, value-gradient, simplex, "
                             "cellular");
  spec.basis.cell = require(noise::parse_cell_return(a.cell), "--cell", a.cell,
                            "f1, f2, f2-f1, id");
  spec.basis.metric = require(noise::parse_metric(a.metric), "--metric", a.metric,
                              "euclidean, manhattan, chebyshev");
  spec.basis.seed = a.seed;
  spec.basis.jitter = a.jitter;
  spec.basis.gradient_weight = a.weight;
  spec.fractal.kind = require(noise::parse_fractal(a.fractal), "--fractal", a.fractal,
                              "none, fbm, turbulence, ridged, hybrid");
  spec.fractal.octaves = a.octaves;
  spec.fractal.lacunarity = a.lacunarity;
  spec.fractal.offset = a.offset_param;
  spec.fractal.ridge_gain = a.ridge_gain;
  if (*a.gain_option && *a.roughness_option) {
    throw UserError("--gain and --roughness both set the amplitude ratio; give only one");
  }
  if (a.tileable) {
    // The image is one period: `frequency` cells across, frequency * H / W cells down.
    if (!(a.frequency >= 1.0f) || std::floor(a.frequency) != a.frequency) {
      throw UserError("--tileable needs an integer --frequency (cells across the image), not " +
                      std::to_string(a.frequency));
    }
    const double down = static_cast<double>(a.frequency) * size.height / size.width;
    if (std::floor(down) != down && dims > 1) {
      throw UserError("--tileable: frequency * height / width = " + std::to_string(down) +
                      " must be an integer so the image is whole periods tall");
    }
    spec.basis.period[0] = static_cast<std::int32_t>(a.frequency);
    if (dims > 1) spec.basis.period[1] = static_cast<std::int32_t>(down);
    if (spec.fractal.kind != noise::Fractal::None && !*a.lacunarity_option) {
      spec.fractal.lacunarity = 2.0f;  // a tile needs whole periods in every octave
    }
  }
  // After --tileable, which may have fixed the lacunarity the roughness refers to.
  spec.fractal.gain = *a.roughness_option ? noise::FractalSpec::gain_for_roughness(
                                                a.roughness, spec.fractal.lacunarity)
                                          : a.gain;
  if (!a.warp.empty()) {
    auto v = parse_floats("--warp", a.warp, 2, 2);
    spec.warp.amplitude = v[0];
    spec.warp.frequency = v[1];
  }
  return spec;
}

void print_point_values(const noise::Noise& n, std::istream& in, const std::string& name,
                        bool gradient) {
  const int dims = n.dims();
  const std::vector<float> points = read_points(in, name, dims, " (--dims)");
  std::ostringstream out;
  char buffer[64];
  for (std::size_t i = 0; i < points.size(); i += static_cast<std::size_t>(dims)) {
    const float* p = &points[i];
    float g[4];
    const float v = n.evaluate(p, gradient ? g : nullptr);
    std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(v));
    out << buffer;
    for (int a = 0; gradient && a < dims; ++a) {
      std::snprintf(buffer, sizeof buffer, " %.9g", static_cast<double>(g[a]));
      out << buffer;
    }
    out << '\n';
  }
  if (in.bad()) throw UserError(name + ": read error");
  std::cout << out.str();
}

image::Image plot_1d(const noise::Noise& n, const NoiseArgs& a, const Size& size,
                     const std::vector<float>& values, double x0, double step) {
  image::PlotSeries series;
  series.color = {0.1f, 0.25f, 0.7f};
  for (std::size_t i = 0; i < values.size(); ++i) {
    series.x.push_back(static_cast<float>(x0 + (static_cast<double>(i) + 0.5) * step));
    series.y.push_back(values[i]);
  }
  image::PlotOptions options;
  options.width = size.width;
  options.height = size.height;
  // The axis shows [-1, 1] (or [0, 1] for unsigned noise), widened to whatever the data reach.
  const bool is_signed = n.range().lo < 0.0f;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  options.y_min = std::min(*lo, is_signed ? -1.0f : 0.0f);
  options.y_max = std::max(*hi, 1.0f);
  options.x_min = series.x.front();
  options.x_max = series.x.back();
  options.title = "1D " + a.type + " noise" + (a.fractal == "none" ? "" : " (" + a.fractal + ")");
  options.x_label = "x";
  return image::plot_lines({series}, options);
}

void run(const NoiseArgs& a) {
  const Size size = parse_size("--size", a.size);
  const int dims = a.dims;
  const noise::Noise n(build_spec(a, dims, size), dims);

  if (!a.points.empty()) {
    if (a.points == "-") return print_point_values(n, std::cin, "<stdin>", a.gradient);
    std::ifstream file(a.points);
    if (!file) throw UserError(a.points + ": cannot open points file");
    return print_point_values(n, file, a.points, a.gradient);
  }
  if (a.output.empty() && !a.stats) throw UserError("give -o OUTPUT, --stats or --points");
  if (!a.output.empty()) write_options(a.compression, a.output);  // checked before the work

  noise::Slice slice;
  slice.width = size.width;
  slice.height = dims == 1 ? 1 : size.height;
  const auto off = parse_floats("--offset", a.offset, 1, 2);  // z and w come from --z, --w
  for (std::size_t k = 0; k < off.size(); ++k) slice.origin[k] = off[k];
  slice.origin[2] = a.z;
  slice.origin[3] = a.w;
  slice.step = static_cast<double>(a.frequency) / size.width;
  image::Image img;
  img.width = slice.width;
  img.height = slice.height;
  img.pixels = noise::sample_slice(n, slice, a.threads);
  const std::vector<float>& values = img.pixels;
  if (a.stats) {
    const noise::ValueStats s = noise::value_stats(values.data(), values.size());
    nlohmann::json j = {{"min", s.min}, {"max", s.max}, {"mean", s.mean}, {"stddev", s.stddev}};
    if (dims > 1) {
      // Spectrum in cycles per pixel, reported in cycles per noise-space unit.
      const auto st = image::spectrum_stats(image::power_spectrum(img, 0, image::Window::Hann));
      j["peak_frequency"] = st.peak_frequency / slice.step;
      j["bandwidth"] = st.bandwidth / slice.step;
      j["frequency_unit"] = "cycles per noise-space unit";
    }
    std::cout << j.dump() << '\n';
  }
  if (a.output.empty()) return;
  const std::filesystem::path out(a.output);
  const bool png = out.extension() == ".png";
  if (dims == 1 && png) {
    return image::write_image(plot_1d(n, a, size, values, slice.origin[0], slice.step), out);
  }
  if (png && n.range().lo < 0.0f) {
    for (float& v : img.pixels) v = 0.5f * v + 0.5f;  // signed [-1, 1] -> [0, 1]
  }
  image::write_image(img, out, write_options(a.compression, a.output));
}

}  // namespace

void add_noise_command(CLI::App& app) {
  auto args = std::make_shared<NoiseArgs>();
  CLI::App* cmd = app.add_subcommand("noise", "Write a noise as an image, a plot, stats or values");
  NoiseArgs& a = *args;
  cmd->add_option("--type", a.type,
                  "white|value|value-linear|gradient|value-gradient|simplex|cellular")
      ->capture_default_str();
  cmd->add_option("--cell", a.cell, "cellular: f1|f2|f2-f1|id")->capture_default_str();
  cmd->add_option("--metric", a.metric, "cellular: euclidean|manhattan|chebyshev")
      ->capture_default_str();
  cmd->add_option("--jitter", a.jitter, "cellular: feature point jitter in [0, 1]")
      ->capture_default_str();
  cmd->add_option("--weight", a.weight, "value-gradient: weight of gradient noise in [0, 1]")
      ->capture_default_str();
  cmd->add_option("--fractal", a.fractal, "none|fbm|turbulence|ridged|hybrid")
      ->capture_default_str();
  cmd->add_option("--octaves", a.octaves, "octaves (may be fractional)")->capture_default_str();
  a.lacunarity_option =
      cmd->add_option("--lacunarity", a.lacunarity, "frequency ratio between octaves")
          ->capture_default_str();
  a.gain_option = cmd->add_option("--gain", a.gain, "amplitude ratio between octaves")
                      ->capture_default_str();
  a.roughness_option = cmd->add_option(
      "--roughness", a.roughness, "beta: amplitude ratio lacunarity^-beta (the seed's fBm)");
  cmd->add_option("--fractal-offset", a.offset_param, "ridged/hybrid offset")
      ->capture_default_str();
  cmd->add_option("--ridge-gain", a.ridge_gain, "ridged: weight gain")->capture_default_str();
  cmd->add_option("--frequency", a.frequency, "lattice cells across the image width")
      ->capture_default_str();
  cmd->add_option("--seed", a.seed, "seed (0: Perlin's reference permutation)")
      ->capture_default_str();
  cmd->add_option("--offset", a.offset, "x,y of the image's corner in noise space")
      ->capture_default_str();
  a.dims_option = cmd->add_option("--dims", a.dims, "1|2|3|4 (3D/4D: a slice at --z, --w)")
                      ->check(CLI::Range(1, 4))
                      ->capture_default_str();
  cmd->add_option("--z", a.z, "z of the slice (3D and 4D)")->capture_default_str();
  cmd->add_option("--w", a.w, "w of the slice (4D)")->capture_default_str();
  cmd->add_option("--size", a.size, "image size WxH")->capture_default_str();
  cmd->add_flag("--tileable", a.tileable, "periodic noise: the image tiles seamlessly");
  cmd->add_option("--warp", a.warp, "A,F: domain perturbation p + A * noise(p * F)");
  cmd->add_option("--threads", a.threads, "threads (0: all)")->capture_default_str();
  add_compression_option(cmd, a.compression);
  CLI::Option* output = cmd->add_option("-o,--output", a.output, "output .png, .exr or .npy");
  CLI::Option* points =
      cmd->add_option("--points", a.points, "file of points (one per line, or - for stdin)")
          ->excludes(output);
  cmd->add_flag("--gradient", a.gradient, "with --points: also print the gradient")->needs(points);
  cmd->add_flag("--stats", a.stats, "print min, max, mean, stddev and spectrum peak as JSON")
      ->excludes(points);
  cmd->callback([args] {
    // Points are 3D unless --dims says otherwise; images default to 2D.
    if (!args->points.empty() && !*args->dims_option) args->dims = 3;
    run(*args);
  });
}

}  // namespace proctex::cli
