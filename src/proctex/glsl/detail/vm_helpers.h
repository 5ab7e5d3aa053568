#pragma once
// GLSL functions that do what the VM's lane functions do (vm/detail/scalar_ops.h) where GLSL's
// own built-in differs or leaves the case undefined: integer division and remainder by zero and
// of negative numbers, float-to-int of NaN and out-of-range values, rounding half away from zero,
// pow of negative bases, smoothstep with equal edges, and the texture building blocks.
#include <string>

#include "proctex/glsl/glsl_library.h"
#include "proctex/ir/ops.h"

namespace proctex::glsl::detail {

// The name of the GLSL function computing `op` (after adding it and what it uses to
// `library`), or empty when a GLSL operator or built-in does it exactly.
std::string vm_helper(ir::Op op, Library& library);

// ptl_catmull_rom(t, k0, k1, k2, k3) and ptl_spline_span(x, knots, out t): noise/spline.cpp.
void add_spline_helpers(Library& library);

}  // namespace proctex::glsl::detail
