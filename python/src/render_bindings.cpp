// proctex.render in C++: a scene file, or a texture on one of the command's objects, rendered
// as `proctex render` renders it (cli/render_command.cpp), to arrays instead of files.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "proctex/base/error.h"
#include "proctex/render/film.h"
#include "proctex/render/object_scene.h"
#include "proctex/render/renderer.h"
#include "proctex/render/scene_file.h"

namespace py = pybind11;

namespace proctex::python {

namespace {

struct RenderRequest {
  std::string input;   // a .toml scene or a .ptl/.ir texture
  std::optional<std::string> object;
  std::vector<std::string> settings;  // NAME=VALUE for the texture's uniforms
  py::object size = py::none();
  std::optional<int> spp, max_depth;
  std::optional<std::string> filter, tone_map;
  std::optional<float> exposure;
  float time = 0.0f;
  int threads = 0;
  bool aovs = false, display = false;
};

render::Scene scene_for(const RenderRequest& r) {
  if (r.input.ends_with(".toml")) {
    if (r.object || !r.settings.empty())
      throw UserError(r.input + ": object= and uniforms apply to a texture; a scene file sets its objects and "
                                "their parameters itself");
    return render::load_scene(r.input);
  }
  return render::object_scene(r.input, r.object.value_or("torus"), r.settings);
}

void apply_settings(const RenderRequest& r, render::Settings& settings) {
  if (!r.size.is_none()) {
    const Size2 size = image_size(r.size, "size");
    settings.width = size.width;
    settings.height = size.height;
  }
  if (r.spp && (*r.spp < 1 || *r.spp > 64)) throw UserError("spp " + std::to_string(*r.spp) + ": must be 1 to 64");
  if (r.spp) settings.spp = *r.spp;
  if (r.max_depth && (*r.max_depth < 0 || *r.max_depth > 64))
    throw UserError("max_depth " + std::to_string(*r.max_depth) + ": must be 0 to 64");
  if (r.max_depth) settings.max_depth = *r.max_depth;
  if (r.filter) {
    const auto filter = render::parse_filter(*r.filter);
    if (!filter) throw UserError("filter '" + *r.filter + "': expected gaussian, mitchell or box");
    settings.filter = *filter;
  }
  if (r.tone_map) {
    const auto tone_map = render::parse_tone_map(*r.tone_map);
    if (!tone_map) throw UserError("tone_map '" + *r.tone_map + "': expected clamp or reinhard");
    settings.tone_map = *tone_map;
  }
  if (r.exposure && !std::isfinite(*r.exposure)) throw UserError("exposure: expected a finite number of stops");
  if (r.exposure) settings.exposure = *r.exposure;
}

// The colour as an (h, w, 3) array, or with aovs a dict of color, normal, depth and albedo.
py::object render_arrays(const RenderRequest& r) {
  if (r.threads < 0) throw UserError("threads must be 0 (all) or more");
  if (!std::isfinite(r.time)) throw UserError("time must be a finite number");
  render::Scene scene = scene_for(r);
  apply_settings(r, scene.settings);
  render::RenderOptions options;
  options.threads = r.threads;
  options.time = r.time;
  options.aovs = r.aovs;
  render::RenderResult result;
  {
    py::gil_scoped_release release;
    result = render::render(scene, options);
    if (r.display) result.color = render::to_display(result.color, scene.settings);
  }
  if (!r.aovs) return image_array(std::move(result.color));
  py::dict out;
  out["color"] = image_array(std::move(result.color));
  out["normal"] = image_array(std::move(result.normal));
  out["depth"] = image_array(std::move(result.depth));
  out["albedo"] = image_array(std::move(result.albedo));
  return out;
}

}  // namespace

void register_render(py::module_& m) {
  m.def("_render",
        [](const std::string& input, std::optional<std::string> object, std::vector<std::string> settings,
           const py::object& size, std::optional<int> spp, std::optional<std::string> filter,
           std::optional<int> max_depth, std::optional<float> exposure, std::optional<std::string> tone_map,
           float time, int threads, bool aovs, bool display) {
          RenderRequest r{input, std::move(object), std::move(settings), size, spp, max_depth, std::move(filter),
                          std::move(tone_map), exposure, time, threads, aovs, display};
          return render_arrays(r);
        },
        py::arg("input"), py::arg("object"), py::arg("settings"), py::arg("size"), py::arg("spp"),
        py::arg("filter"), py::arg("max_depth"), py::arg("exposure"), py::arg("tone_map"), py::arg("time"),
        py::arg("threads"), py::arg("aovs"), py::arg("display"));
}

}  // namespace proctex::python
