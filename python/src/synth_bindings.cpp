// proctex.synth in C++: example-based synthesis of an image (`proctex synth EXEMPLAR --size WxH`,
// cli/synth_command.cpp), from an image file or an array, to the output and the coordinate map.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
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
  image::Image exemplar;
  if (py::isinstance<py::str>(r.exemplar)) {
    name = r.exemplar.cast<std::string>();
    exemplar = image::read_image(name);
  } else {
    exemplar = array_image(r.exemplar, "exemplar");
  }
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
}

}  // namespace proctex::python
