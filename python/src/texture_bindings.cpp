// proctex.Texture in C++: compile once, set uniforms, bake to (h, w, 4) arrays and evaluate at
// point arrays, with the GIL released while the VM runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bindings.h"
#include "errors.h"
#include "proctex/base/error.h"
#include "proctex/image/image.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/conventions.h"
#include "proctex/texture/image_texture.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/points.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace py = pybind11;

namespace proctex::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

class PyTexture {
 public:
  explicit PyTexture(texture::CompileResult result) {
    if (!result.texture) raise_compile_error(result);
    texture_ = result.texture;
    parameters_ = std::make_unique<vm::ParameterValues>(texture_->executable());
  }

  // {name: value}: a float, int or bool, or a list of them for vectors, matrices and arrays.
  py::dict uniforms() const {
    py::dict out;
    const auto& params = texture_->program().params;
    const auto& values = parameters_->all_bits();
    for (std::size_t p = 0; p < params.size(); ++p) {
      py::list components;
      for (std::size_t c = 0; c < params[p].regs.size(); ++c) {
        const std::uint32_t bits = values[p][c];
        switch (texture_->program().regs[params[p].regs[c]].type) {
          case ir::Type::Float: components.append(ir::bits_float(bits)); break;
          case ir::Type::Int: components.append(static_cast<std::int32_t>(bits)); break;
          case ir::Type::Bool: components.append(bits != 0); break;
        }
      }
      out[py::str(params[p].name)] = components.size() == 1 ? components[0] : py::object(components);
    }
    return out;
  }

  void set(const py::kwargs& kw) {
    for (const auto& [key, value] : kw) {
      const std::string name = py::str(key);
      if (is_sampler(name)) {
        set_texture(name, value);
        continue;
      }
      std::vector<double> numbers;
      if (py::isinstance<py::sequence>(value) && !py::isinstance<py::str>(value)) {
        for (const py::handle item : value) numbers.push_back(item.cast<double>());
      } else {
        numbers.push_back(value.cast<double>());
      }
      parameters_->set(name, numbers);
      if (std::find(set_names_.begin(), set_names_.end(), name) == set_names_.end()) set_names_.push_back(name);
    }
  }

  py::array_t<float> bake(const py::object& size, const std::array<float, 4>& region, int spp, bool tileable,
                          float time, int threads) const {
    texture::BakeOptions options;
    const Size2 wh = image_size(size, "size");
    options.width = wh.width;
    options.height = wh.height;
    for (float r : region)
      if (!std::isfinite(r)) throw UserError("region: the corners must be finite numbers");
    if (spp < 1 || spp > 64) throw UserError("spp " + std::to_string(spp) + ": must be from 1 to 64");
    if (threads < 0) throw UserError("threads must be 0 (all) or more");
    options.region = region;
    options.spp = spp;
    options.tileable = tileable;
    options.time = time;
    options.threads = threads;
    // As `proctex bake`: the tools' uniforms (u_resolution, iTime, ...) for this image, unless set.
    texture::FrameInputs frame;
    frame.width = options.width;
    frame.height = options.height;
    frame.time = time;
    texture::bind_conventions(*parameters_, frame, set_names_);
    image::Image image;
    {
      py::gil_scoped_release release;
      texture::bake_into(*texture_, *parameters_, options, image);
    }
    return image_array(std::move(image));
  }

  py::array_t<float> evaluate(const FloatArray& P, const py::object& N, const py::object& uv, float time,
                              int threads) const {
    if (P.ndim() != 2 || P.shape(1) != 3) throw UserError("P must be an (N, 3) array, got shape " + shape_text(P));
    const std::size_t count = static_cast<std::size_t>(P.shape(0));
    std::vector<std::array<float, 3>> points(count);
    std::memcpy(points.data(), P.data(), count * sizeof(points[0]));
    texture::PointOptions options;
    options.time = time;
    if (threads < 0) throw UserError("threads must be 0 (all) or more");
    options.threads = threads;
    if (!N.is_none()) {
      const auto n = N.cast<FloatArray>();
      if (n.ndim() != 2 || n.shape(1) != 3 || static_cast<std::size_t>(n.shape(0)) != count)
        throw UserError("N must be an (N, 3) array like P, got shape " + shape_text(n));
      options.normals.resize(count);
      std::memcpy(options.normals.data(), n.data(), count * sizeof(options.normals[0]));
    }
    if (!uv.is_none()) {
      const auto u = uv.cast<FloatArray>();
      if (u.ndim() != 2 || u.shape(1) != 2 || static_cast<std::size_t>(u.shape(0)) != count)
        throw UserError("uv must be an (N, 2) array, one row per point, got shape " + shape_text(u));
      options.uvs.resize(count);
      std::memcpy(options.uvs.data(), u.data(), count * sizeof(options.uvs[0]));
    }
    std::vector<std::array<float, 4>> colors;
    {
      py::gil_scoped_release release;
      colors = texture::evaluate_points(*texture_, *parameters_, points, options);
    }
    py::array_t<float> out({static_cast<py::ssize_t>(count), py::ssize_t{4}});
    std::memcpy(out.mutable_data(), colors.data(), count * sizeof(colors[0]));
    return out;
  }

  std::string file_name() const { return texture_->file_name(); }

 private:
  bool is_sampler(const std::string& name) const {
    for (const ir::TextureSlot& slot : texture_->program().textures)
      if (slot.name == name) return true;
    return false;
  }

  // An image file ("FILE[:WRAP]", as --set takes it), or an (h, w[, c]) array of linear values
  // (row 0 the top, as bake returns them) with repeat wrapping.
  void set_texture(const std::string& name, const py::handle& value) {
    if (py::isinstance<py::str>(value)) {
      texture::apply_setting(*parameters_, name + "=" + value.cast<std::string>());
    } else {
      const image::Image image = array_image(py::reinterpret_borrow<py::object>(value), name.c_str());
      parameters_->set_texture(name, texture::make_image_texture(image, vm::TextureWrap::Repeat, false, name));
      texture::bind_channel_resolution(*parameters_, name);
    }
    if (std::find(set_names_.begin(), set_names_.end(), name) == set_names_.end()) set_names_.push_back(name);
  }

  std::shared_ptr<const texture::Texture> texture_;
  std::unique_ptr<vm::ParameterValues> parameters_;
  std::vector<std::string> set_names_;  // uniforms set by the caller, which conventions leave alone
};

}  // namespace

void register_texture(py::module_& m) {
  py::class_<PyTexture>(m, "_Texture")
      .def_static("compile", [](const std::string& source, const std::string& name) {
        return PyTexture(texture::Texture::compile(source, name));
      })
      .def_static("load", [](const std::string& path) { return PyTexture(texture::Texture::load(path)); })
      .def_property_readonly("uniforms", &PyTexture::uniforms)
      .def_property_readonly("file_name", &PyTexture::file_name)
      .def("set", &PyTexture::set)
      .def("bake", &PyTexture::bake, py::arg("size"), py::arg("region"), py::arg("spp"), py::arg("tileable"),
           py::arg("time"), py::arg("threads"))
      .def("evaluate", &PyTexture::evaluate, py::arg("P"), py::arg("N"), py::arg("uv"), py::arg("time"),
           py::arg("threads"));
}

}  // namespace proctex::python
