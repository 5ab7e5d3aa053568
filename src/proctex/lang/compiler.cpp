#include "proctex/lang/compiler.h"

#include <algorithm>
#include <string>
#include <string_view>

#include "proctex/ir/conventions.h"
#include "proctex/lang/detail/checker.h"
#include "proctex/lang/detail/lexer.h"
#include "proctex/lang/detail/lowering.h"
#include "proctex/lang/detail/parser.h"

namespace proctex::lang {

namespace {

// `text` (fixed, correct PTL) as top-level items whose tokens are all placed at `loc`.
std::vector<detail::TopLevel> parse_at(std::string_view text, SourceLoc loc) {
  std::vector<Diagnostic> none;
  std::vector<detail::Token> tokens = detail::lex(text, none);
  for (detail::Token& t : tokens) t.loc = loc;
  return std::move(detail::parse(tokens, none).items);
}

// A Shadertoy shader: a program that defines `void mainImage(out vec4 fragColor, in vec2
// fragCoord)` gets the declarations of the Shadertoy uniforms it uses but does not declare
// (texture/conventions.h binds them) and, when it has no main, the main Shadertoy runs it with
// (one that has, such as `--show`'s rewriting, calls mainImage itself). These are placed at
// mainImage's name, so that a mainImage of another signature is reported there.
void add_shadertoy_frame(detail::TranslationUnit& unit, const std::vector<detail::Token>& tokens) {
  const detail::FunctionDecl* image = nullptr;
  std::vector<std::string_view> declared;
  bool has_main = false;
  for (const detail::TopLevel& item : unit.items) {
    has_main = has_main || (item.function && item.function->name == "main");
    if (item.function && item.function->name == "mainImage" && item.function->body) image = item.function.get();
    if (item.var)
      for (const detail::Declarator& d : item.var->vars) declared.push_back(d.name);
  }
  if (!image) return;
  std::vector<detail::TopLevel> items;
  for (const ir::ConventionUniform& uniform : ir::convention_uniforms()) {
    if (uniform.tool != ir::ShaderTool::Shadertoy) continue;
    const std::string_view name = uniform.name;
    const bool used = std::any_of(tokens.begin(), tokens.end(), [&](const detail::Token& t) {
      return t.kind == detail::Tok::Identifier && t.text == name;
    });
    if (!used || std::find(declared.begin(), declared.end(), name) != declared.end()) continue;
    const std::string declaration = "uniform " + std::string(uniform.type) + " " + std::string(name) + ";";
    for (detail::TopLevel& item : parse_at(declaration, image->loc)) items.push_back(std::move(item));
  }
  for (detail::TopLevel& item : unit.items) items.push_back(std::move(item));
  if (!has_main)
    for (detail::TopLevel& item : parse_at("void main() { mainImage(gl_FragColor, gl_FragCoord.xy); }", image->loc))
      items.push_back(std::move(item));
  unit.items = std::move(items);
}

}  // namespace

CompileOutput compile(std::string_view source, std::string_view file_name, const ir::ConstantEvaluator& evaluate,
                      const CompileOptions& options) {
  CompileOutput out;
  const std::vector<detail::Token> tokens = detail::lex(source, out.diagnostics);
  detail::TranslationUnit unit = detail::parse(tokens, out.diagnostics);
  add_shadertoy_frame(unit, tokens);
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
