#include "errors.h"

#include "proctex/base/error.h"

namespace py = pybind11;

namespace proctex::python {

namespace {

py::object* compile_error = nullptr;

}  // namespace

void register_errors(py::module_& m) {
  static py::exception<UserError> error(m, "Error", PyExc_ValueError);
  // A subclass of proctex.Error whose instances carry .diagnostics (set where raised).
  static py::exception<UserError> compile(m, "CompileError", error.ptr());
  compile_error = new py::object(compile);  // lives as long as the interpreter
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UserError& e) {
      error(e.what());
    }
  });
}

py::object compile_error_type() { return *compile_error; }

}  // namespace proctex::python
