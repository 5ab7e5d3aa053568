#include "proctex/lang/compiler.h"

#include <algorithm>

#include "proctex/lang/detail/checker.h"
#include "proctex/lang/detail/lexer.h"
#include "proctex/lang/detail/lowering.h"
#include "proctex/lang/detail/parser.h"

namespace proctex::lang {

CompileOutput compile(std::string_view source, std::string_view file_name, const ir::ConstantEvaluator& evaluate,
                      const CompileOptions& options) {
  CompileOutput out;
  const std::vector<detail::Token> tokens = detail::lex(source, out.diagnostics);
  detail::TranslationUnit unit = detail::parse(tokens, out.diagnostics);
  detail::CheckedProgram checked;
  detail::check(unit, checked, out.diagnostics, detail::CheckOptions{options.warnings, &evaluate});
  if (!has_errors(out.diagnostics)) {
    try {
      out.program = detail::lower_program(checked, file_name, evaluate);
    } catch (const detail::ProgramTooLarge&) {
      out.diagnostics.push_back(Diagnostic{
          Severity::Error, checked.main ? checked.main->loc : SourceLoc{1, 1},
          "the program is too large after inlining its functions (more than " +
              std::to_string(detail::kMaxInstructions) + " instructions)"});
    }
  }
  std::stable_sort(out.diagnostics.begin(), out.diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     if (a.loc.line != b.loc.line) return a.loc.line < b.loc.line;
                     return a.loc.column < b.loc.column;
                   });
  // A macro that uses its argument twice would report the argument's problem twice, at one place.
  out.diagnostics.erase(std::unique(out.diagnostics.begin(), out.diagnostics.end(),
                                    [](const Diagnostic& a, const Diagnostic& b) {
                                      return a.severity == b.severity && a.loc.line == b.loc.line &&
                                             a.loc.column == b.loc.column && a.message == b.message;
                                    }),
                        out.diagnostics.end());
  return out;
}

}  // namespace proctex::lang
