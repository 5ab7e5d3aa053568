#pragma once
// Python exceptions for proctex's errors: proctex.Error (a ValueError) for what a caller did
// wrong, with the command's own message, and proctex.CompileError for a texture's diagnostics.
#include <pybind11/pybind11.h>

namespace proctex::python {

void register_errors(pybind11::module_& m);

// The proctex.CompileError class (registered by register_errors).
pybind11::object compile_error_type();

}  // namespace proctex::python
