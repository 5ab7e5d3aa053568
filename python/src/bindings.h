#pragma once
// The parts of the _proctex extension module, one file each.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "proctex/image/image.h"

namespace proctex::python {

void register_noise(pybind11::module_& m);
void register_texture(pybind11::module_& m);
void register_rd(pybind11::module_& m);
void register_render(pybind11::module_& m);
void register_synth(pybind11::module_& m);

// A picture's or grid's size: an int (square) or (width, height), each side 1 to 16384, as the
// command's --size; UserError naming `what` otherwise.
struct Size2 {
  int width = 0, height = 0;
};
Size2 image_size(const pybind11::object& size, const char* what);

// The image as an (h, w, channels) float32 array that owns its pixels (no copy).
pybind11::array_t<float> image_array(image::Image image);
// An (h, w) or (h, w, c) array (any real dtype, converted to float32) as an image; UserError
// naming `what` for another shape or for non-finite values.
image::Image array_image(const pybind11::object& array, const char* what);

// "(3, 4)": an array's shape for messages.
inline std::string shape_text(const pybind11::array& a) {
  std::string s = "(";
  for (pybind11::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace proctex::python
