#include "errors.h"

#include "proctex/base/error.h"
#include "proctex/texture/texture.h"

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

[[noreturn]] void raise_compile_error(const texture::CompileResult& result) {
  py::list diagnostics;
  for (const Diagnostic& d : result.diagnostics) {
    py::dict item;
    item["file"] = result.file_name;
    item["line"] = d.loc.line;
    item["column"] = d.loc.column;
    item["severity"] = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "note";
    item["message"] = d.message;
    diagnostics.append(item);
  }
  py::object error = compile_error_type()(result.formatted());
  error.attr("diagnostics") = diagnostics;
  PyErr_SetObject(compile_error_type().ptr(), error.ptr());
  throw py::error_already_set();
}

}  // namespace proctex::python
