#pragma once
// One point's evaluation, statement by statement, in source terms (`proctex bake --points -
// --trace`): the scalar reference executor runs the point and reports every instruction it
// executes; consecutive instructions of one source line make one step, shown with the line's
// text, the variable it sets (from the statement: `float t = ...`, `color.x = ...`) and the
// value it got. Loops show each iteration's steps; branches not taken do not appear.
#include <array>
#include <string>
#include <vector>

#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::texture {

struct TraceStep {
  int line = 0;
  std::string text;                 // the source line, trimmed
  std::string target;               // what the statement sets, or "" (a condition, a call)
  std::vector<std::string> values;  // its components as text ("0.418", "true", "3")
};

struct TraceOptions {
  float time = 0.0f;
  std::uint64_t max_iterations = 1'000'000;
  std::size_t max_steps = 2000;  // the trace stops there (a long loop), saying so
};

struct Trace {
  std::vector<TraceStep> steps;
  bool truncated = false;
  std::array<float, 4> color{};  // the point's RGBA, as evaluate_points gives it
};

// The trace of the point P = point (N = (0, 0, 1), uv = (x, y), as --points evaluates);
// `source` is the texture's source text, for the statements' lines.
Trace trace_point(const Texture& texture, const vm::ParameterValues& parameters, const std::string& source,
                  const std::array<float, 3>& point, const TraceOptions& options = {});

// The trace as text: one "LINE | statement    target = value" row per step.
std::string format_trace(const Trace& trace);

}  // namespace proctex::texture
