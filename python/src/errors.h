#pragma once
// Python exceptions for proctex's errors: proctex.Error (a ValueError) for what a caller did
// wrong, with the command's own message, and proctex.CompileError for a texture's diagnostics.
#include <pybind11/pybind11.h>

#include "proctex/texture/texture.h"

namespace proctex::python {

void register_errors(pybind11::module_& m);

// The proctex.CompileError class (registered by register_errors).
pybind11::object compile_error_type();

// Raises proctex.CompileError with the formatted diagnostics as its message and each one as a
// dict in .diagnostics.
[[noreturn]] void raise_compile_error(const texture::CompileResult& result);

}  // namespace proctex::python
