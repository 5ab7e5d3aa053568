// Argument checks shared by the bindings (bindings.h).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "bindings.h"
#include "proctex/base/error.h"

namespace py = pybind11;

namespace proctex::python {

Size2 image_size(const py::object& size, const char* what) {
  Size2 out;
  try {
    if (py::isinstance<py::int_>(size)) {
      out.width = out.height = size.cast<int>();
    } else {
      const auto wh = size.cast<std::array<int, 2>>();
      out.width = wh[0];
      out.height = wh[1];
    }
  } catch (const py::cast_error&) {
    throw UserError(std::string(what) + " " + std::string(py::str(py::repr(size))) +
                    ": give an int (a square) or (width, height), each side from 1 to 16384");
  }
  if (out.width < 1 || out.height < 1 || out.width > 16384 || out.height > 16384)
    throw UserError(std::string(what) + " " + std::to_string(out.width) + "x" + std::to_string(out.height) +
                    ": each side must be from 1 to 16384");
  return out;
}

py::array_t<float> image_array(image::Image image) {
  auto owned = std::make_unique<image::Image>(std::move(image));
  image::Image* raw = owned.release();
  // The capsule frees the image when the array (and every view of it) is gone.
  py::capsule owner(raw, [](void* p) { delete static_cast<image::Image*>(p); });
  return py::array_t<float>({raw->height, raw->width, raw->channels}, raw->pixels.data(), owner);
}

image::Image array_image(const py::object& object, const char* what) {
  py::array_t<float, py::array::c_style | py::array::forcecast> array;
  try {
    array = object.cast<py::array_t<float, py::array::c_style | py::array::forcecast>>();
  } catch (const std::exception&) {  // py::cast_error, or NumPy's ValueError (py::error_already_set)
    throw UserError(std::string(what) + ": expected an image file name or an (h, w) or (h, w, channels) array of numbers");
  }
  if ((array.ndim() != 2 && array.ndim() != 3) || (array.ndim() == 3 && (array.shape(2) < 1 || array.shape(2) > 4)))
    throw UserError(std::string(what) + ": expected an (h, w) or (h, w, 1..4) array, got shape " + shape_text(array));
  if (array.shape(0) < 1 || array.shape(1) < 1 || array.shape(0) > 16384 || array.shape(1) > 16384)
    throw UserError(std::string(what) + ": each side must be from 1 to 16384, got shape " + shape_text(array));
  const int channels = array.ndim() == 3 ? static_cast<int>(array.shape(2)) : 1;
  image::Image image(static_cast<int>(array.shape(1)), static_cast<int>(array.shape(0)), channels);
  std::copy_n(array.data(), image.pixels.size(), image.pixels.begin());
  for (float v : image.pixels)
    if (!std::isfinite(v)) throw UserError(std::string(what) + ": the array has non-finite values");
  return image;
}

}  // namespace proctex::python
