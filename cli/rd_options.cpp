#include "cli/rd_options.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "cli/noise_options.h"
#include "cli/texture_loading.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/rd/resample.h"
#include "proctex/texture/bake.h"

namespace proctex::cli {

GridSize parse_grid_size(const std::string& text) {
  if (text.find('x') == std::string::npos) {
    const Size s = parse_size("--size", text + "x" + text);
    return {s.width, s.height};
  }
  const Size s = parse_size("--size", text);
  return {s.width, s.height};
}

std::pair<std::string, float> parse_param(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SettingError("param", "'" + text + "'", ": expected NAME=VALUE, e.g. s=0.0125");
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  try {
    return {name, parse_floats("--param " + name, value, 1, 1)[0]};
  } catch (const UserError&) {
    throw SettingError("param", name + "=" + value, ": '" + value + "' is not a number (or not one a float can hold)");
  }
}

AnisotropySetting parse_anisotropy(const std::string& text) {
  AnisotropySetting setting;
  std::string values = text;
  const auto eq = text.find('=');
  if (eq != std::string::npos) {
    setting.species = text.substr(0, eq);
    values = text.substr(eq + 1);
  }
  const std::vector<float> v = parse_floats("--anisotropy", values, 2, 3);
  setting.value = {v[0], v[1], v.size() > 2 ? v[2] : 0.0f};
  if (!(v[0] > 0.0f) || !(v[1] > 0.0f))
    throw SettingError("anisotropy", "'" + text + "'", ": AX and AY scale diffusion and must be above 0");
  return setting;
}

std::vector<rd::Anisotropy> resolve_anisotropy(const std::vector<AnisotropySetting>& settings,
                                               const std::vector<std::string>& species) {
  if (settings.empty()) return {};
  std::vector<rd::Anisotropy> out(species.size());
  for (const AnisotropySetting& s : settings) {
    bool found = s.species.empty();
    for (std::size_t i = 0; i < species.size(); ++i) {
      if (s.species.empty() || species[i] == s.species) {
        out[i] = s.value;
        found = true;
      }
    }
    if (!found) {
      std::string names;
      for (const std::string& n : species) names += (names.empty() ? "" : ", ") + n;
      throw SettingError("anisotropy", s.species + "=...", ": no chemical '" + s.species +
                      "' in this model (its chemicals: " + names + ")");
    }
  }
  return out;
}

DiffusionMapSpec parse_diffusion_map(const std::string& text) {
  DiffusionMapSpec spec;
  spec.path = text;
  const auto colon = text.rfind(':');
  if (colon != std::string::npos && text.find(',', colon) != std::string::npos) {
    const std::vector<float> range =
        parse_floats("--diffusion-map", text.substr(colon + 1), 2, 2);
    spec.path = text.substr(0, colon);
    spec.min = range[0];
    spec.max = range[1];
    if (!(spec.min > 0.0f) || !(spec.max > 0.0f))
      throw UserError("--diffusion-map '" + text +
                      "': MIN and MAX scale diffusion and must be above 0");
  }
  if (spec.path.empty()) throw UserError("--diffusion-map '" + text + "': no file given");
  return spec;
}

std::vector<float> load_diffusion_scale(const DiffusionMapSpec& spec, int width, int height) {
  image::Image map;
  if (spec.path.ends_with(".ptl") || spec.path.ends_with(".ir")) {
    const auto texture = load_texture(spec.path);
    vm::ParameterValues parameters(texture->executable());
    texture::BakeOptions options;
    options.width = width;
    options.height = height;
    map = texture::bake(*texture, parameters, options);
  } else {
    map = image::read_image(spec.path);
  }
  std::vector<float> scale = rd::resample_luminance(map, width, height);
  for (float& v : scale) {
    if (!std::isfinite(v))
      throw UserError("--diffusion-map " + spec.path + ": the map has non-finite values");
    v = spec.min + std::clamp(v, 0.0f, 1.0f) * (spec.max - spec.min);
  }
  return scale;
}

std::vector<Stage> stages_of(const RdArgs& args) {
  if (!args.stages.empty()) return args.stages;
  Stage one;
  one.steps = args.steps;
  return {one};
}

std::vector<std::uint8_t> frozen_cells(const Freeze& freeze, const rd::Model& model,
                                       const std::vector<std::vector<float>>& planes,
                                       std::vector<std::uint8_t> frozen, int stage) {
  int species = -1;
  for (std::size_t s = 0; s < model.species().size(); ++s)
    if (model.species()[s] == freeze.species) species = static_cast<int>(s);
  if (species < 0)
    throw UserError("stage " + std::to_string(stage) + ": freeze: the " + model.name() + " model has no chemical '" +
                    freeze.species + "'");
  const std::vector<float>& v = planes[static_cast<std::size_t>(species)];
  frozen.resize(v.size(), 0);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (freeze.above ? v[i] > freeze.threshold : v[i] < freeze.threshold) frozen[i] = 1;
  return frozen;
}

void note_substeps(const rd::StepPlan& plan, float dt, const char* what) {
  if (plan.substeps <= 1) return;
  std::fprintf(stderr,
               "proctex: note: --dt %g exceeds the explicit stability limit %g for %s; taking %d sub-steps "
               "of %g per step (--strict refuses instead)\n",
               static_cast<double>(dt), static_cast<double>(plan.limit), what, plan.substeps,
               static_cast<double>(plan.dt));
}

rd::Boundary parse_boundary(const std::string& text) {
  if (const auto boundary = rd::parse_boundary(text)) return *boundary;
  throw SettingError("boundary", "'" + text + "'", ": expected periodic or zero-flux");
}

}  // namespace proctex::cli
