#pragma once
// The IR's text form, for people (`proctex ir TEX.ptl`) and for tests (`proctex run-ir`).
//
//   ; proctex IR
//   source "brick.ptl"
//   input %0:f P.x
//   field %2:f b
//   param vec2 BrickSize %3:F %4:F = 0.3 0.15
//   output color gl_FragColor %20:f %21:f %22:f %23:F
//   discard %30:b
//   name %7 position.x
//     %6:F = const 0.5
//     %7:f = fdiv %0, %3            @6:16
//     br_none %8, L0
//   L0:
//     %9:f, %10:f = noise{basis=gradient fractal=fbm dims=1 gradient=1} %5, %40, ...
//     loop_tick #0                  @7:3
//
// A register's first mention carries its type letter (f float, i int, b bool), upper-case when
// the register is uniform. Output roles: color, normal, opacity, other. A `field` line is a
// surface field (FieldBinding): a float input the caller supplies by name.
#include <string>

#include "proctex/ir/program.h"

namespace proctex::ir {

std::string print(const Program& program);

// Text of one instruction without location, e.g. "%7:f = fdiv %0, %3" (for traces and messages).
std::string print_instruction(const Program& program, const Instruction& instruction);

std::string_view output_role_name(OutputRole role);
std::string_view noise_basis_name(NoiseBasis basis);
std::string_view noise_fractal_name(NoiseFractal fractal);
std::string_view noise_cell_name(NoiseCellReturn cell);
std::string_view noise_metric_name(NoiseMetric metric);

// The text of a constant of type `type` with these bits: "0.5", "-3", "true", "inf", "nan".
std::string constant_text(Type type, std::uint32_t bits);

}  // namespace proctex::ir
