// _proctex: the native part of the proctex Python package (python/proctex/__init__.py).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "errors.h"

PYBIND11_MODULE(_proctex, m) {
  m.doc() = "proctex: procedural textures (noise, PTL textures, reaction-diffusion, rendering, synthesis) for NumPy";
  proctex::python::register_errors(m);
  pybind11::module_ noise = m.def_submodule("noise", "noise grids and point evaluation");
  proctex::python::register_noise(noise);
  proctex::python::register_texture(m);
  pybind11::module_ rd = m.def_submodule("rd", "reaction-diffusion on grids and mesh surfaces");
  proctex::python::register_rd(rd);
  proctex::python::register_render(m);
  proctex::python::register_synth(m);
}
