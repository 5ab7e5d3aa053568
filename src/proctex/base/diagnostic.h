#pragma once
// A message about a user's source file (a PTL program, IR text, a scene): where and what.
// format_diagnostic() renders it as compilers do:
//   brick.ptl:7:5: error: 'posiiton' was not declared
//       posiiton = MCposition / BrickSize;
//       ^
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/source_loc.h"

namespace proctex {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::string message;
};

// "file:line:col: error: message", then the source line and a caret under the column when the
// location is known and the source is given.
std::string format_diagnostic(const Diagnostic& diagnostic, std::string_view file_name,
                              std::string_view source);
std::string format_diagnostics(const std::vector<Diagnostic>& diagnostics,
                               std::string_view file_name, std::string_view source);
bool has_errors(const std::vector<Diagnostic>& diagnostics);

}  // namespace proctex
