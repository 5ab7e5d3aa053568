// proctex.synth in C++: example-based synthesis of an image (`proctex synth EXEMPLAR --size WxH`,
// cli/synth_command.cpp), from an image file or an array, to the output and the coordinate map;
// or on a mesh's surface (`--mesh`, cli/synth_surface.cpp) to colours at points.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "bindings.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/surface/direction_field.h"
#include "proctex/surface/hierarchy.h"
#include "proctex/surface/surface_mesh.h"
#include "proctex/surface/sweep.h"
#include "proctex/synth/surface_synthesis.h"
#include "proctex/synth/synthesis.h"

namespace py = pybind11;

namespace proctex::python {

namespace {

struct SynthRequest {
  py::object exemplar;  // a file name or an array
  py::object size;
  std::string method = "coherence", search = "tree";
  synth::SynthOptions options;
};

image::Image exemplar_image(const py::object& exemplar, std::string& name) {
  if (!py::isinstance<py::str>(exemplar)) return array_image(exemplar, "exemplar");
  name = exemplar.cast<std::string>();
  return image::read_image(name);
}

struct MeshSynthRequest {
  py::object exemplar;
  std::string mesh, direction = "along-y", search = "tree";
  surface::HierarchyOptions hierarchy;
  synth::SurfaceSynthOptions options;
};

// On a mesh's surface (Turk 2001), as `proctex synth EXEMPLAR --mesh MESH` with a preset
// --direction: the finest level's colours (n, channels), positions and normals (n, 3).
py::tuple synthesize_on_mesh(MeshSynthRequest& r) {
  const auto search = synth::parse_search(r.search);
  if (!search) throw UserError("search " + r.search + ": unknown; give exhaustive or tree");
  r.options.search = *search;
  r.hierarchy.seed = r.options.seed;
  r.hierarchy.threads = r.options.threads;
  synth::check_surface_synth_options(r.options);
  surface::check_hierarchy_options(r.hierarchy);
  if (!surface::is_direction_preset(r.direction))
    throw UserError("direction " + r.direction + ": give along-x|y|z or around-x|y|z (key files and textures are the command's)");
  std::string name = "exemplar";
  const image::Image exemplar = exemplar_image(r.exemplar, name);
  if (exemplar.width < synth::kMinExemplarSide || exemplar.height < synth::kMinExemplarSide)
    throw UserError(name + ": the exemplar is " + std::to_string(exemplar.width) + "x" +
                    std::to_string(exemplar.height) + "; it must be at least 32x32 pixels");
  std::unique_ptr<surface::PointHierarchy> hierarchy;
  std::vector<synth::SurfaceSynthLevel> levels;
  {
    py::gil_scoped_release release;
    const surface::SurfaceMesh surface = surface::prepare_surface(mesh::load_mesh(r.mesh), r.mesh);
    hierarchy = std::make_unique<surface::PointHierarchy>(surface::build_hierarchy(surface, r.hierarchy));
    const std::vector<Vec3f> guide = surface::preset_directions(r.direction, hierarchy->levels[0]);
    const auto field = surface::hierarchy_directions(*hierarchy, {}, guide, 40, r.options.threads);
    const auto sweep = surface::sweep_distances(*hierarchy, field, 60, r.options.threads);
    levels = synth::synthesize_on_surface(exemplar, *hierarchy, field, sweep, r.options);
  }
  const surface::CellGraph& finest = hierarchy->levels[0];
  const auto count = static_cast<py::ssize_t>(finest.size());
  py::array_t<float> colours({count, py::ssize_t{exemplar.channels}});
  std::copy(levels[0].colours.begin(), levels[0].colours.end(), colours.mutable_data());
  py::array_t<float> positions({count, py::ssize_t{3}}), normals({count, py::ssize_t{3}});
  for (std::size_t i = 0; i < finest.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      positions.mutable_data()[3 * i + c] = finest.sites[i].position[c];
      normals.mutable_data()[3 * i + c] = finest.normals[i][c];
    }
  return py::make_tuple(colours, positions, normals);
}

// The output (h, w, channels) and the coordinates (h, w, 2) as int32 (x, y) of the exemplar pixel
// each output pixel shows.
py::tuple synthesize(SynthRequest& r) {
  synth::SynthOptions& o = r.options;
  const Size2 size = image_size(r.size, "size");
  o.width = size.width;
  o.height = size.height;
  const auto method = synth::parse_method(r.method);
  if (!method) throw UserError("method " + r.method + ": unknown; give coherence or wei-levoy");
  o.method = *method;
  const auto search = synth::parse_search(r.search);
  if (!search) throw UserError("search " + r.search + ": unknown; give exhaustive or tree");
  o.search = *search;
  if (o.threads < 0) throw UserError("threads must be 0 (all) or more");
  std::string name = "exemplar";
  const image::Image exemplar = exemplar_image(r.exemplar, name);
  synth::SynthResult result;
  {
    py::gil_scoped_release release;
    try {
      result = synth::synthesize(exemplar, o);
    } catch (const UserError& e) {
      throw UserError(name + ": " + e.what());  // as the command says it
    }
  }
  py::array_t<std::int32_t> coords({py::ssize_t{result.coords.height}, py::ssize_t{result.coords.width}, py::ssize_t{2}});
  std::int32_t* out = coords.mutable_data();
  for (const synth::Coord c : result.coords.coords) {
    *out++ = c.x;
    *out++ = c.y;
  }
  return py::make_tuple(image_array(std::move(result.image)), coords);
}

}  // namespace

void register_synth(py::module_& m) {
  m.def("_synth",
        [](const py::object& exemplar, const py::object& size, const std::string& method, int levels,
           int neighbourhood, const std::string& search, float jitter, int passes, int similar, bool tileable,
           std::uint64_t seed, int threads) {
          SynthRequest r{exemplar, size, method, search, {}};
          r.options.levels = levels;
          r.options.neighbourhood = neighbourhood;
          r.options.jitter = jitter;
          r.options.passes = passes;
          r.options.similar = similar;
          r.options.tileable = tileable;
          r.options.seed = seed;
          r.options.threads = threads;
          return synthesize(r);
        },
        py::arg("exemplar"), py::arg("size"), py::arg("method"), py::arg("levels"), py::arg("neighbourhood"),
        py::arg("search"), py::arg("jitter"), py::arg("passes"), py::arg("similar"), py::arg("tileable"),
        py::arg("seed"), py::arg("threads"));
  m.def("_synth_mesh",
        [](const py::object& exemplar, const std::string& mesh, std::size_t vertices, const std::string& direction,
           int levels, int neighbourhood, const std::string& search, int passes, int similar, std::uint64_t seed,
           int threads) {
          MeshSynthRequest r{exemplar, mesh, direction, search, {}, {}};
          r.hierarchy.finest = vertices;
          r.hierarchy.levels = levels;
          r.options.neighbourhood = neighbourhood;
          r.options.passes = passes;
          r.options.similar = similar;
          r.options.seed = seed;
          r.options.threads = threads;
          return synthesize_on_mesh(r);
        },
        py::arg("exemplar"), py::arg("mesh"), py::arg("vertices"), py::arg("direction"), py::arg("levels"),
        py::arg("neighbourhood"), py::arg("search"), py::arg("passes"), py::arg("similar"), py::arg("seed"),
        py::arg("threads"));
}

}  // namespace proctex::python
