// Argument checks shared by the bindings (bindings.h).
#include <pybind11/stl.h>

#include <array>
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

}  // namespace proctex::python
